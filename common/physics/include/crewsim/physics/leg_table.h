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
// The tables are built once from ComputeRowerBodies (rower_model.h) at
// uniformly spaced x and interpolated with Catmull-Rom cubics (C1).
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
           double x_max, int n = 96);
  LegTable() = default;

  /// Interpolated aggregates at x (clamped to the table). No allocation.
  LegAggregates At(double x) const;
  double x_min() const { return x0_; }
  double x_max() const { return x0_ + dx_ * (n_ - 1); }

 private:
  static constexpr int kFields = 11;  // S0(2) S1(2) S2(2) J0 K1 K2 D1 + spare
  double x0_ = 0.0, dx_ = 1.0, inv_dx_ = 1.0, m_ = 0.0;
  int n_ = 0;
  std::vector<std::array<double, kFields>> rows_;
};

}  // namespace crewsim::physics
