#include "crewsim/physics/hydrostatics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "crewsim/util/check.h"

namespace crewsim::physics {
namespace {

// Residuals of the equilibrium: relative weight-buoyancy imbalance and the
// horizontal (world X) offset of B from G, m.
Eigen::Vector2d Residual(const HgvFit& fit, double rho_w, double m_total, const Vector2& p_HG_H,
                         double y_H, double psi) {
  const HullGeometry g = fit.Evaluate(y_H, psi);
  const Vector2 p_GB_W = RotateZ(psi, g.p_HB_H - p_HG_H);
  return {(rho_w * g.V_imm - m_total) / m_total, p_GB_W.x()};
}

}  // namespace

FloatingEquilibrium SolveFloatingEquilibrium(const HgvFit& fit, double rho_w, double m_total,
                                             const Vector2& p_HG_H) {
  util::RequireInRange("SolveFloatingEquilibrium", "rho_w", rho_w, 990.0, 1030.0, "kg/m^3");
  util::RequirePositive("SolveFloatingEquilibrium", "m_total", m_total, "kg");
  util::RequireFinite("SolveFloatingEquilibrium", "p_HG_H.x", p_HG_H.x());
  util::RequireFinite("SolveFloatingEquilibrium", "p_HG_H.y", p_HG_H.y());
  const HgvFit::Grid& grid = fit.grid();
  const double h_y = 1e-6 * (grid.y_max - grid.y_min);
  const double h_psi = 1e-6 * (grid.psi_max - grid.psi_min);
  Eigen::Vector2d x(0.5 * (grid.y_min + grid.y_max), 0.0);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d r = Residual(fit, rho_w, m_total, p_HG_H, x(0), x(1));
    Eigen::Matrix2d J;
    J.col(0) = (Residual(fit, rho_w, m_total, p_HG_H, x(0) + h_y, x(1)) -
                Residual(fit, rho_w, m_total, p_HG_H, x(0) - h_y, x(1))) / (2.0 * h_y);
    J.col(1) = (Residual(fit, rho_w, m_total, p_HG_H, x(0), x(1) + h_psi) -
                Residual(fit, rho_w, m_total, p_HG_H, x(0), x(1) - h_psi)) / (2.0 * h_psi);
    const Eigen::Vector2d step = J.fullPivLu().solve(-r);
    x += step;
    // Keep the iterate inside the grid (the fit is clamped outside it).
    x(0) = std::clamp(x(0), grid.y_min, grid.y_max);
    x(1) = std::clamp(x(1), grid.psi_min, grid.psi_max);
    if (std::abs(step(0)) < 1e-12 && std::abs(step(1)) < 1e-12) break;
  }
  const Eigen::Vector2d r = Residual(fit, rho_w, m_total, p_HG_H, x(0), x(1));
  CREWSIM_THROW_UNLESS(std::abs(r(0)) < 1e-9 && std::abs(r(1)) < 1e-9,
                       "SolveFloatingEquilibrium: no equilibrium of m_total = ", m_total,
                       " kg with G at (", p_HG_H.x(), ", ", p_HG_H.y(),
                       ") m inside the fitted grid y_H in [", grid.y_min, ", ", grid.y_max,
                       "] m, psi in [", grid.psi_min, ", ", grid.psi_max,
                       "] rad (residuals ", r(0), ", ", r(1), " m; last y_H = ", x(0),
                       " m, psi = ", x(1), " rad)");
  return {x(0), x(1)};
}

}  // namespace crewsim::physics
