// Polynomial fit of the HGV variables in heave and pitch, SPRINT eq. (21).
#pragma once

#include <array>

#include "crewsim/physics/boat_class.h"
#include "crewsim/physics/hull_surface.h"

namespace crewsim::physics {

/// Eq. (21): each HGV variable chi (V_imm, the two coordinates of p_HB_H,
/// Gamma_s, Gamma_w, l_wl) is fitted offline, by least squares over a grid of
/// exact HullSurface::Compute values, with a polynomial of total degree 3 in
/// heave y_H and pitch psi (10 coefficients):
///   chi(y_H, psi) = sum_{i+j<=3} a_ij s^i t^j,
///   s = (y_H - y_c) / y_s,  t = (psi - psi_c) / psi_s,
/// where (y_c, psi_c) is the grid centre and (y_s, psi_s) its half-widths
/// (centred, scaled variables keep the normal equations well conditioned;
/// the paper's a_ij in raw p_H,Z and psi are a linear re-expansion of these).
/// Evaluate is the online, allocation-free, exception-free path.
class HgvFit {
 public:
  /// A rectangular grid in (y_H, psi); y in m, psi in rad.
  struct Grid {
    double y_min = 0.0, y_max = 0.0;
    int n_y = 0;
    double psi_min = 0.0, psi_max = 0.0;
    int n_psi = 0;
  };
  /// The fitted variables, in the order of the coefficient table.
  enum Variable { kVimm = 0, kBx, kBy, kGammaS, kGammaW, kLwl, kNumVariables };
  static constexpr int kNumCoefficients = 10;

  /// Fits every variable over `grid` (n_y, n_psi >= 4, non-empty ranges).
  /// Throws crewsim::Error if the grid is bad or the hull is dry anywhere on it.
  static HgvFit Fit(const HullSurface& surface, const Grid& grid);

  /// A grid that covers every state the hull reaches with total floating mass
  /// from m_min to m_max (kg): the level heaves of those loads (found by
  /// bisection on the exact surface) widened by 0.02 m either way, and pitch
  /// +-min(0.02 rad, T_mid / (l_wl/2)) where T_mid is the level immersion
  /// at the mid load (so the waterline ends move at most about one draught).
  /// 21 x 15 points.
  static Grid DefaultGrid(const HullSurface& surface, double m_min, double m_max,
                          double rho_w = 998.2);
  /// DefaultGrid for the lightest to the heaviest crew of a class (hull_params.h).
  static Grid DefaultGrid(const HullSurface& surface, BoatClass boat, double rho_w = 998.2);
  /// DefaultGrid when the load is unknown: the design displacement is taken
  /// where the level waterline length reaches 0.95 LengthOverall (racing
  /// shells: Lazauskas tables), the loads from 0.55 to 1.4 times it.
  static Grid DefaultGrid(const HullSurface& surface);

  /// HGV variables at (y_H, psi); outside the grid the inputs are clamped to
  /// it (check InRange to flag). No allocation, no exception.
  HullGeometry Evaluate(double y_H, double psi) const;
  /// True when (y_H, psi) lies inside the fitted grid.
  bool InRange(double y_H, double psi) const {
    return y_H >= grid_.y_min && y_H <= grid_.y_max && psi >= grid_.psi_min &&
           psi <= grid_.psi_max;
  }

  /// Largest relative residual on the grid over all variables: max |fit - exact|
  /// divided by max |exact| of that variable.
  double max_rel_residual() const;
  /// Same, for one variable.
  double rel_residual(Variable v) const { return rel_residual_[static_cast<std::size_t>(v)]; }
  const Grid& grid() const { return grid_; }
  /// Coefficients a_ij of one variable in the scaled variables (s, t), in
  /// the order 1, s, t, s^2, s t, t^2, s^3, s^2 t, s t^2, t^3.
  const std::array<double, kNumCoefficients>& coefficients(Variable v) const {
    return coef_[static_cast<std::size_t>(v)];
  }

 private:
  HgvFit() = default;
  static std::array<double, kNumCoefficients> Monomials(double s, double t);

  Grid grid_{};
  double y_c_ = 0.0, inv_y_s_ = 1.0, psi_c_ = 0.0, inv_psi_s_ = 1.0;
  std::array<std::array<double, kNumCoefficients>, kNumVariables> coef_{};
  std::array<double, kNumVariables> rel_residual_{};
};

}  // namespace crewsim::physics
