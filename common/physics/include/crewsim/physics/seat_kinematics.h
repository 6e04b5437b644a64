// What one seat contributes to the crew-boat equations at one instant.
//
// Both seat sources fill it: the closed-loop synthetic rower
// (synthetic_rower.h) and time-stamped rig samples (recorded_seat.h). The
// rower's massive bodies are placed by two coordinates relative to the hull:
//   x_SF   seat position along the rail, measured from the foot-stretcher
//          point F toward the bow, m (Fig. 9: p_HS - p_HF along e_x);
//   theta  trunk angle: direction of hip -> shoulder from the hull +x axis,
//          rad (pi/2 upright, > pi/2 leaning toward the stern at the catch).
// Their accelerations are affine in the hull's forward acceleration v_dot,
// because the synthetic rower's sweep rate depends on boat speed (blade
// slip): x_SF_ddot = x_ddot0 + x_ddot1 v_dot (x_ddot1 = 0 for rig data).
#pragma once

#include <array>

namespace crewsim::physics {

inline constexpr int kMaxOarsPerSeat = 2;

struct OarState {
  double phi = 0.0;       ///< sweep angle, rad (oar.h convention)
  double phi_dot = 0.0;   ///< rad/s
  double alpha = 0.0;     ///< vertical angle, rad (hand above the pin > 0)
  double F = 0.0;         ///< handle force magnitude on the oar, N (>= 0 pulling)
  double F_bn = 0.0;      ///< normal force of the water on the blade, N (>0 propulsive)
  double cos_phi = 1.0, sin_phi = 0.0;  ///< of phi, filled by the source (hot path)
  double cos_alpha = 1.0, sin_alpha = 0.0;  ///< of alpha
};

struct SeatKinematics {
  double x_SF = 0.0, x_SF_dot = 0.0, x_ddot0 = 0.0, x_ddot1 = 0.0;
  double theta = 0.0, theta_dot = 0.0, theta_ddot0 = 0.0, theta_ddot1 = 0.0;
  int n_oars = 1;
  std::array<OarState, kMaxOarsPerSeat> oar{};
  bool blade_in_water = false;  ///< drive phase
  bool present = true;          ///< false: the seat is passive (rower holds still)
};

}  // namespace crewsim::physics
