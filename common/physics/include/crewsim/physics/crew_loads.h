// Per-seat loads once the hull accelerations are known: the foot-stretcher
// force P, the seat force Q, the oarlock forces T and the joint moments, from
// the rower's inverse dynamics (eq. 28) and the oar balance (eq. 26).
#pragma once

#include <array>

#include "crewsim/physics/crew_boat_model.h"
#include "crewsim/physics/crew_dynamics.h"
#include "crewsim/physics/rower_model.h"
#include "crewsim/physics/seat_kinematics.h"

namespace crewsim::physics {

struct SeatLoads {
  RowerLoads rower;                ///< P, Q (on the rower) and joint moments
  /// Force of each oar ON its oarlock pin (on the hull), hull frame, N (= -T_H).
  std::array<Vector3, kMaxOarsPerSeat> T_on_hull_H{};
  Vector2 F_hands_H{0.0, 0.0};     ///< force of the handles ON the hands, N
  double F_total = 0.0;            ///< sum of handle forces, N
};

/// The rower's reference points (S, Sh, Ha) with their rates, from the seat
/// coordinates; accelerations use the solved forward acceleration v_dot.
RowerPoints SeatRowerPoints(const SeatModel& seat, const SeatKinematics& k, double v_dot);

SeatLoads ComputeSeatLoads(const SeatModel& seat, const SeatKinematics& k, const HullState& hull,
                           const CrewDynamicsResult& dyn);

}  // namespace crewsim::physics
