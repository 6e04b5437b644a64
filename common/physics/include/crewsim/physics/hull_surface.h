// Interface of an exact hull shape: intersects the hull surface with the water plane.
#pragma once

#include "crewsim/physics/hull_geometry.h"

namespace crewsim::physics {

/// An exact (and possibly slow) description of the hull surface. Used offline
/// to tabulate the HGV variables that HgvFit approximates for the online model
/// (SPRINT section IV-A, after eq. 20). Hull frame per frames.h: origin at the
/// hull CoG H, x toward the bow, y up, z to starboard.
class HullSurface {
 public:
  virtual ~HullSurface() = default;

  /// HGV variables when H is at world height y_H above the still-water plane
  /// (m; negative when H is below it) and the hull is pitched by psi (rad,
  /// bow up > 0). A hull point (x, y) is under water when
  ///   y_W = y_H + x sin(psi) + y cos(psi) < 0.
  /// A hull entirely out of the water returns V_imm = 0 and zero surfaces.
  virtual HullGeometry Compute(double y_H, double psi) const = 0;

  /// Length overall of the hull, m.
  virtual double LengthOverall() const = 0;
};

}  // namespace crewsim::physics
