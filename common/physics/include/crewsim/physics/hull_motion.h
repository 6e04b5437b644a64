// Planar motion of the hull frame H in the world frame W, and the world
// acceleration of a point moving relative to the hull.
#pragma once

#include "crewsim/physics/frames.h"

namespace crewsim::physics {

/// The hull's planar rigid motion at one instant: acceleration of the hull
/// CoG H in W, pitch psi and its first two derivatives.
struct HullMotion {
  Vector2 a_WH_W{0.0, 0.0};  ///< acceleration of H in W, m/s^2
  double psi = 0.0;          ///< pitch, rad (bow up > 0)
  double psi_dot = 0.0;      ///< pitch rate, rad/s
  double psi_ddot = 0.0;     ///< pitch acceleration, rad/s^2
};

/// World acceleration of a point G given its position p_HG_H, velocity v_HG_H
/// and acceleration a_HG_H relative to the hull (expressed in H):
///   a_WG_W = a_WH_W + R(psi) [a_HG_H + psi_ddot e_z x p_HG_H
///                             - psi_dot^2 p_HG_H + 2 psi_dot e_z x v_HG_H]
inline Vector2 PointAccelerationW(const HullMotion& hull, const Vector2& p_HG_H,
                                  const Vector2& v_HG_H, const Vector2& a_HG_H) {
  const Vector2 a_rel_H = a_HG_H + hull.psi_ddot * PerpZ(p_HG_H) -
                          hull.psi_dot * hull.psi_dot * p_HG_H +
                          2.0 * hull.psi_dot * PerpZ(v_HG_H);
  return hull.a_WH_W + RotateZ(hull.psi, a_rel_H);
}

}  // namespace crewsim::physics
