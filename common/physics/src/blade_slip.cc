#include "crewsim/physics/blade_slip.h"

#include <cmath>

#include "crewsim/util/check.h"

namespace crewsim::physics {

void BladeSlipParams::validate() const {
  util::RequireInRange("BladeSlipParams", "C2", C2, 1.0, 1000.0, "N s^2/m^2");
}

SweepRate SweepRateFromHandleForce(double sqrt_F, double v, double cos_phi, double sin_phi,
                                   double l_i, double l_b, const BladeSlipParams& p) {
  // (S2) u = sqrt(F l_i / (l_b C2)) = sqrt(F) k,  phi_dot = (u + v cos phi) / l_b
  const double k = std::sqrt(l_i / (l_b * p.C2));
  SweepRate r;
  r.u = sqrt_F * k;
  r.phi_dot = (r.u + v * cos_phi) / l_b;
  r.dphi_dot_dsqrtF = k / l_b;
  r.dphi_dot_dv = cos_phi / l_b;
  r.dphi_dot_dphi = -v * sin_phi / l_b;
  return r;
}

}  // namespace crewsim::physics
