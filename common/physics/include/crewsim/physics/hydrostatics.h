// Buoyancy (SPRINT eq. 9) and the floating equilibrium of a loaded hull.
#pragma once

#include "crewsim/physics/hgv_fit.h"
#include "crewsim/physics/hull_geometry.h"

namespace crewsim::physics {

/// (9) A = rho_w g V_imm e_Y: the hydrostatic force on the hull, world frame, N.
/// It acts at the centre of buoyancy B (g.p_HB_H). Hot path: no allocation.
inline Vector2 BuoyancyForceW(const HullGeometry& g, double rho_w) {
  return {0.0, rho_w * kGravity * g.V_imm};
}

/// The buoyancy moment about H of eq. (8), p_HB x A (z component, N m), with
/// p_HB expressed in the world frame as R_Z(psi) p_HB_H (eq. 22).
inline double BuoyancyMomentZ(const HullGeometry& g, double rho_w, double psi) {
  return Cross2(RotateZ(psi, g.p_HB_H), BuoyancyForceW(g, rho_w));
}

/// Static floating attitude of the hull.
struct FloatingEquilibrium {
  double y_H = 0.0;  ///< world height of H above the still water, m
  double psi = 0.0;  ///< pitch, rad (bow up > 0)
};

/// Solves for the attitude at which a total mass m_total (kg) with its CoG G at
/// p_HG_H (hull frame, m) floats at rest: weight = buoyancy,
///   rho_w V_imm(y_H, psi) = m_total,
/// and B on the vertical through G (zero buoyancy moment about G),
///   [R_Z(psi) (p_HB_H - p_HG_H)]_x = 0.
/// Newton on the two unknowns with a finite-difference Jacobian of the fit,
/// started at the level grid centre. Throws crewsim::Error if the solution
/// leaves the fitted grid or Newton fails to converge.
FloatingEquilibrium SolveFloatingEquilibrium(const HgvFit& fit, double rho_w, double m_total,
                                             const Vector2& p_HG_H);

}  // namespace crewsim::physics
