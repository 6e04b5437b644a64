// Recorded rig files: the force path of the paper, from a rig's own sensors.
//
// CSV, comma separated, one header line naming the columns (any order;
// unknown columns are ignored, '#' lines are comments):
//   t_s            time, s, strictly increasing
//   seat_m         seat position from the foot-stretcher point F along the rail, m
//   theta_rad      optional: trunk angle (hip to shoulder) from the hull +x axis, rad;
//                  absent: shoulders above the seat (the paper's rule)
//   phi_1_rad, alpha_1_rad       oar 1 (port oar for sculls, the only oar for sweep)
//   F_1_N          handle force, N  -- or --  omega_1_radps: flywheel speed, rad/s,
//                  turned into F by the PDD model (eq. 1, 2, 7) with a causal
//                  differentiator (handle_force_estimator.h)
//   phi_2_rad, alpha_2_rad, F_2_N | omega_2_radps    oar 2 (starboard scull)
// Angles follow oar.h: phi < 0 toward the catch, alpha > 0 with the hand
// above the pin.
#pragma once

#include <string>
#include <vector>

#include "crewsim/physics/pdd.h"
#include "crewsim/physics/recorded_seat.h"

namespace crewsim::config {

struct RigFile {
  std::vector<physics::RigSample> samples;
  int n_oars = 1;
  bool force_from_flywheel = false;
  long flywheel_samples_invalid = 0;  ///< below the PDD validity speed or unprimed: F = 0
};

/// Reads a rig file; errors name the file, line and column. `pdd` converts
/// flywheel speed to force when the file has omega columns.
RigFile LoadRigFile(const std::string& path, const physics::PddParams& pdd);

/// Writes samples in the same format (F columns), e.g. to record a synthetic seat.
void WriteRigFile(const std::string& path, const std::vector<physics::RigSample>& samples, int n_oars);

}  // namespace crewsim::config
