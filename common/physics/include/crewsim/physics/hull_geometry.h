// The hull geometry variability (HGV) variables chi of the SPRINT paper, eq. (21).
#pragma once

#include "crewsim/physics/frames.h"

namespace crewsim::physics {

/// The HGV variables chi of eq. (21) at one (heave, pitch) state: everything
/// the hull model needs from the intersection of the hull with the still-water
/// plane. Computed exactly (slowly) by a HullSurface or approximated (fast) by
/// an HgvFit.
struct HullGeometry {
  double V_imm = 0.0;    ///< immersed volume, m^3 (eq. 9)
  Vector2 p_HB_H{0, 0};  ///< centre of buoyancy B relative to the hull CoG H, hull frame, m (eq. 8)
  double Gamma_s = 0.0;  ///< wetted surface, m^2 (eq. 13, 15)
  double Gamma_w = 0.0;  ///< square of the waterline beam, m^2 (eq. 17)
  double l_wl = 0.0;     ///< waterline length along hull x, m (Reynolds length l_h, eq. 14)
};

}  // namespace crewsim::physics
