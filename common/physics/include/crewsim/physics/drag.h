// Hydrodynamic and air drag on the hull, SPRINT eq. (10)-(20).
#pragma once

#include "crewsim/physics/hull_geometry.h"

namespace crewsim::physics {

/// Drag parameters. Sources in docs/model.md, section 6.
struct DragParams {
  /// Water density rho_w, kg/m^3 (fresh water at 20 C, standard tables).
  double rho_w = 998.2;
  /// Dynamic viscosity of water mu_w, Pa s (20 C, standard tables).
  double mu_w = 1.0016e-3;
  /// Waterline entry (bow) half-angle kappa_entry, degrees (eq. 16). With
  /// kappa_finish the sum is 20 deg, so c_f = 0.194 c_s and skin + form is
  /// about 1.2 x skin (Scragg & Nelson 1993, REFERENCE.md).
  double kappa_entry_deg = 10.0;
  /// Waterline finish (stern) half-angle kappa_finish, degrees (eq. 16).
  double kappa_finish_deg = 10.0;
  /// Wave factor c_w of eq. (17). 0.005 gives wave drag about 5-6 % of the
  /// total at race speed (Tuck & Lazauskas, REFERENCE.md); the paper's 0.03
  /// would give about 40 % of skin drag.
  double c_w = 0.005;
  /// Air drag factor of eq. (18), N s^2 / (m^2 kg^(2/3)) (after [18]).
  double c_air = 0.02;

  /// Throws crewsim::Error naming the field: rho_w in [990, 1030] kg/m^3,
  /// mu_w in [5e-4, 2e-3] Pa s, each kappa in [0, 45] deg, c_w in [0, 0.1],
  /// c_air in [0, 0.1].
  void validate() const;
};

/// Reynolds number below which SkinFrictionCoefficient holds c_s constant
/// (the ITTC line is singular at Re = 100 and meaningless below about 1e5).
inline constexpr double kMinReynolds = 1e5;

/// (14) ITTC-1957 line c_s = 0.075 / (log10 Re - 2)^2, evaluated at
/// max(Re, kMinReynolds) (NaN also maps to kMinReynolds). No exception.
double SkinFrictionCoefficient(double Re);

/// The four parts of the drag coefficient C of eq. (20), N s^2/m^2.
struct DragBreakdown {
  double skin = 0.0;  ///< (13) rho_w c_s Gamma_s / 2
  double form = 0.0;  ///< (15)-(16) rho_w c_f Gamma_s / 2, c_f = 0.0097 (kappa_f + kappa_e) c_s
  double wave = 0.0;  ///< (17) rho_w c_w Gamma_w / 2
  double air = 0.0;   ///< (18) c_air m_total^(2/3)
  double total() const { return skin + form + wave + air; }
};

/// Each part of C at hull speed v (m/s, either sign) and total mass m_total
/// (boat + crew, kg). Re = |v| l_wl rho_w / mu_w (eq. 14 with the kinematic
/// viscosity). Hot path: no allocation, no exception.
DragBreakdown DragComponents(const DragParams& p, const HullGeometry& g, double v,
                             double m_total);

/// (20) C = rho_w/2 [(c_s + c_f) Gamma_s + c_w Gamma_w] + c_air m_total^(2/3),
/// N s^2/m^2. Hot path: no allocation, no exception.
double DragCoefficientC(const DragParams& p, const HullGeometry& g, double v, double m_total);

/// (19) R = -C v |v|: drag force along hull x, N (opposes v).
double DragForceX(const DragParams& p, const HullGeometry& g, double v, double m_total);

}  // namespace crewsim::physics
