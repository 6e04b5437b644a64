// Oar model of SPRINT section IV-B (Filippeschi & Ruffaldi 2013, eq. 23-27):
// oar angles from the hand position, and the static balance of a massless,
// rigid oar without blade slip.
//
// Everything is in the hull frame H (frames.h: x toward the bow, y up, z to
// starboard) relative to the oarlock pin O of the oar. Rowers face the stern.
//
// Angles (Fig. 4 of the paper, adapted to our axes):
//   phi   = 0 with the shaft perpendicular to the hull; phi < 0 toward the
//           catch (handle toward the stern, blade toward the bow), phi > 0
//           toward the finish.
//   alpha > 0 when the hand is above the oarlock (blade lowered).
// With s_H the unit vector from O toward the hand,
//   starboard oar (blade at +z):  s_H = (sin phi cos alpha, sin alpha, -cos phi cos alpha)
//   port oar      (blade at -z):  s_H = (sin phi cos alpha, sin alpha, +cos phi cos alpha)
// so that p_OHa_H = l_i s_H and p_OBl_H = -l_b s_H (a straight oar).
//
// Departures from the paper (docs/model.md, section 7): our x points to the
// bow, so (24)-(25) become phi = atan2(x, -z) (starboard) and atan2(x, z)
// (port) rather than the paper's atan2(x, z) and pi - atan2(x, z); and (26)
// leaves the blade force's component along the shaft free: we take it zero.
#pragma once

#include "crewsim/physics/frames.h"

namespace crewsim::physics {

/// Side of the boat the oarlock (and the blade) is on.
enum class OarSide { kPort, kStarboard };

/// Geometry of one oar. Defaults: a scull (rowingphysics rigging defaults,
/// /work/shared/REFERENCE.md: inboard 0.88 m, overall 2.88 m, blade 0.082 m^2).
struct OarGeometry {
  double l_i = 0.88;  ///< inboard: handle grip centre to oarlock pin, m (rowingphysics)
  double l_o = 2.0;  ///< outboard: pin to blade tip, m (overall 2.88 m, rowingphysics)
  double blade_length = 0.47;  ///< blade length along the shaft, m ([U] typical scull blade)
  double blade_height_h_b = 0.24;  ///< blade height h_b (Fig. 5, eq. 4), m ([U] typical scull)
  double blade_area = 0.082;  ///< blade area, m^2 (rowingphysics)

  /// Pin to blade centre of pressure, m: l_b = l_o - blade_length / 2 (the
  /// paper's Bl, taken at the middle of the blade).
  double l_b() const { return l_o - 0.5 * blade_length; }

  /// Throws crewsim::Error naming the field, bound and value.
  /// l_i in [0.5, 1.5] m, l_o in [1.0, 3.5] m, blade_length in [0.2, 0.8] m (so
  /// always shorter than l_o), blade_height_h_b in [0.1, 0.4] m, blade_area in [0.03, 0.2] m^2.
  void validate() const;
};

/// A scull with the rowingphysics rigging defaults (same as OarGeometry{}).
OarGeometry DefaultScull();

/// A sweep oar: inboard 1.15 m, overall 3.75 m ([U] common rigging charts,
/// REFERENCE.md); blade 0.55 m x 0.25 m, area 0.11 m^2 ([U] typical big blade).
OarGeometry DefaultSweepOar();

/// Oar angles, rad (conventions in the file comment).
struct OarAngles {
  double alpha = 0.0;  ///< vertical angle, rad; > 0 with the hand above the oarlock
  double phi = 0.0;    ///< horizontal angle, rad; < 0 toward the catch, > 0 toward the finish
};

/// (23)-(25) adapted to our axes: angles of the oar whose hand is at p_OHa_H
/// (hand relative to the oarlock pin, hull frame).
///   alpha = asin(p_y / |p|)                       (23)
///   phi   = atan2(p_x, -p_z) starboard            (24)
///   phi   = atan2(p_x, +p_z) port                 (25)
/// Throws crewsim::Error if |p_OHa_H| is zero or not finite.
OarAngles OarAnglesFromHand(const Vector3& p_OHa_H, OarSide side);

/// Exact inverse of OarAnglesFromHand with |p_OHa_H| = l_i: p_OHa_H = l_i s_H.
Vector3 HandFromOarAngles(const OarAngles& a, double l_i, OarSide side);

/// Position of the blade centre Bl relative to the pin, hull frame, for a
/// straight rigid oar: p_OBl_H = -l_b s_H.
Vector3 BladeCentreFromOarAngles(const OarAngles& a, double l_b, OarSide side);

/// (27) unit vector of the hand force: horizontal, perpendicular to the shaft,
/// toward the bow when the shaft is perpendicular to the hull.
///   starboard: (cos phi, 0,  sin phi);  port: (cos phi, 0, -sin phi)
Vector3 HandForceDirection(double phi, OarSide side);

/// Forces on one massless oar, hull frame, N.
struct OarForces {
  Vector3 F_H{0.0, 0.0, 0.0};    ///< (27) force of the rower's hand ON the oar at Ha
  Vector3 F_b_H{0.0, 0.0, 0.0};  ///< force of the water ON the blade at Bl
  Vector3 T_H{0.0, 0.0, 0.0};  ///< force of the pin ON the oar (the oar pushes the hull with -T_H)
};

/// (26) static balance of the oar for a handle force of magnitude F (N; F > 0
/// pulls the handle toward the bow: the drive):
///   0 = T + F + F_b,   0 = p_OHa x F + p_OBl x F_b.
/// With p_OBl = -(l_b / l_i) p_OHa the moment equation gives
/// s x (l_i F - l_b F_b) = 0; taking F_b perpendicular to the shaft (the free
/// shaft-wise component set to zero) gives F_b = (l_i / l_b) F: horizontal,
/// the same direction as F (propulsive in the drive), and T = -(F + F_b).
/// Validates g; throws if F is not finite.
OarForces SolveOarBalance(double F, const OarAngles& a, const OarGeometry& g, OarSide side);

}  // namespace crewsim::physics
