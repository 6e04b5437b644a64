// `crewsim rig-setup`: SPRINT's force-rendering regulations for one rig and
// oar (SPRINT paper III-A, Fig. 5-6; physics/vertical_forces.h): the
// counterbalance mass m_c (eq. 5, as the moment balance it abbreviates) that
// renders the outdoor oar's weight at the hand, and the spring setting that
// renders the hydrostatic force, with the angles where the spring gives
// amplified feedback (it pushes harder than the water would).
#pragma once

#include <string>

#include "crewsim/physics/vertical_forces.h"

namespace crewsim::session {

enum class OarType { kScull, kSweep };

/// Outdoor oar parameters for a scull (vertical_forces.h defaults) or a sweep
/// oar: inboard 1.16 m, overall 3.76 m (rowingphysics rigging defaults),
/// balance point 47 % from the handle, blade 0.50 m long, area 0.11 m^2
/// x 6 mm, oar mass 2.4 kg [typical carbon sweep oar, assumed].
physics::OarVerticalParams OutdoorOar(OarType type);

struct RigSetupRequest {
  OarType oar = OarType::kScull;
  physics::OarVerticalParams outdoor = OutdoorOar(OarType::kScull);  ///< the oar to render
  physics::SprintOarRig rig;   ///< SPRINT oar and counterbalance lever (r = inboard by default)
  double alpha_f = 0.16;       ///< rad, angle where the spring meets the hydrostatic force; (alpha_0, 1.2]
  double l_k = 0.15;           ///< m, spring contact distance from the oarlock
  double alpha_max = 0.5;      ///< rad, end of the amplified-feedback scan; (alpha_f, 1.2]
  void validate() const;
};

struct RigSetupReport {
  double m_c = 0.0;            ///< kg, counterbalance mass
  double F_v_weight = 0.0;     ///< N, hand force it renders with the blade out (up > 0)
  double alpha_0 = 0.0, alpha_e = 0.0;  ///< rad, blade contact and shaft entry (4)
  physics::RigSpring spring;   ///< fitted spring: k, l_k, alpha_s, F_p
  physics::AmplifiedRegion amplified;  ///< over (alpha_f, alpha_max]
};

/// Throws crewsim::Error naming the field on bad input.
RigSetupReport ComputeRigSetup(const RigSetupRequest& req);

/// Human-readable report (several lines, SI with degrees in brackets).
std::string FormatRigSetup(const RigSetupRequest& req, const RigSetupReport& r);

}  // namespace crewsim::session
