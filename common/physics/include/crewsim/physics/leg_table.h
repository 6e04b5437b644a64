// Precomputed lower-body aggregates of one seat as functions of the seat
// position x_SF, for the crew-boat right-hand side.
//
// Pelvis, thigh and calf are placed by x_SF alone (eq. 30, with the calf
// length varying with the seat as the paper does for the ankle), so their
// contribution to the coupled hull equations is a set of smooth functions of
// x = x_SF. With p_b(x) the CoG of body b relative to H (hull frame), gamma_b
// its angle relative to the hull, and ' = d/dx:
//   S0 = sum m p         S1 = sum m p'        S2 = sum m p''
//   J0 = sum (m |p|^2 + I)
//   K1 = sum (m p x p' + I gamma')   K2 = sum (m p x p'' + I gamma'')
//   D1 = sum m p . p'
// so that, for a seat moving with x_dot and x_ddot,
//   sum m v_rel = S1 x_dot,   sum m a_rel = S2 x_dot^2 + S1 x_ddot,
//   sum (m p x a_rel + I gamma_ddot_r) = K2 x_dot^2 + K1 x_ddot,
//   sum m p . v_rel = D1 x_dot.
// Only S0, J0 and K1 are interpolated; the others are their exact
// derivatives, since p' x p' = 0:
//   S1 = S0',  S2 = S0'',  K2 = K1',  D1 = J0' / 2,
// so the right-hand side is the exact dynamics of one smooth mass
// distribution and momentum is conserved to the integrator's tolerance.
// At uniformly spaced knots ComputeRowerBodies (rower_model.h) gives the
// values and analytic derivatives; S0 and J0 are quintic Hermite (value,
// first and second derivative matched: C2, error O(h^6)), K1 cubic Hermite
// (value and first derivative: C1, so K2 is continuous).
#pragma once

#include <array>
#include <vector>

#include "crewsim/physics/anthropometry.h"
#include "crewsim/physics/frames.h"

namespace crewsim::physics {

struct LegAggregates {
  double m = 0.0;
  Vector2 S0{0, 0}, S1{0, 0}, S2{0, 0};
  double J0 = 0.0, K1 = 0.0, K2 = 0.0, D1 = 0.0;
};

class LegTable {
 public:
  /// Tabulates x_SF in [x_min, x_max] (m) at n points for a rower whose
  /// stretcher point is p_HF_H and whose pelvis centre rides h_SF above it.
  LegTable(const RowerSegments& seg, const Vector2& p_HF_H, double h_SF, double x_min,
           double x_max, int n = 160);
  LegTable() = default;

  /// Interpolated aggregates at x (clamped to the table). No allocation.
  LegAggregates At(double x) const;
  double x_min() const { return x0_; }
  double x_max() const { return x0_ + dx_ * (n_ - 1); }

 private:
  struct Knot {
    std::array<double, 4> f{}, df{}, ddf{};  // S0x, S0y, J0, K1 (ddf of K1 unused)
  };
  double x0_ = 0.0, dx_ = 1.0, inv_dx_ = 1.0, m_ = 0.0;
  int n_ = 0;
  std::vector<Knot> knots_;
};

}  // namespace crewsim::physics
