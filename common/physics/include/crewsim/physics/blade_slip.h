// Blade-water interaction for the closed-loop synthetic rower.
//
// The paper (Sec. IV-B) neglects blade slip: the measured handle force is
// carried to the blade by a massless lever. A synthetic rower has no rig to
// measure, so the water must push back: after Cabrera, Ruina & Kleshnev
// (2006, Hum. Mov. Sci. 25:192-220) the force of the water on the blade,
// normal to it, is
//   F_bn = C2 u |u|,   u = l_b phi_dot - v cos(phi)                    (S1)
// where u is the blade's normal velocity through the water (positive when the
// blade moves sternward through the water), l_b the pin-to-blade-centre
// distance, v the boat's forward speed and phi the sweep angle (frames.h,
// oar.h). With the massless oar of eq. (26), F_bn l_b = F l_i, so a handle
// force F fixes the slip speed and the sweep rate:
//   u = sqrt(F l_i / (l_b C2)),   phi_dot = (u + v cos phi) / l_b.      (S2)
#pragma once

namespace crewsim::physics {

struct BladeSlipParams {
  /// Blade force coefficient C2, N s^2/m^2, per blade. Cabrera, Ruina &
  /// Kleshnev 2006: 58.7 for a scull, 84.5 for a sweep blade.
  double C2 = 58.7;
  void validate() const;
};

inline constexpr double kC2Scull = 58.7;
inline constexpr double kC2Sweep = 84.5;

/// Sweep rate (S2) and its partial derivatives, for a handle force F >= 0.
struct SweepRate {
  double phi_dot = 0.0;   ///< rad/s
  double u = 0.0;         ///< blade normal slip speed, m/s
  double dphi_dot_dsqrtF = 0.0;  ///< d phi_dot / d sqrt(F), rad/s per sqrt(N)
  double dphi_dot_dv = 0.0;      ///< d phi_dot / d v, rad/m
  double dphi_dot_dphi = 0.0;    ///< d phi_dot / d phi, 1/s
};

/// (S2) given sqrt(F) (the synthetic rower's force profile is defined by its
/// square root so that d sqrt(F)/dt stays finite where F starts from zero).
/// cos_phi and sin_phi are those of the sweep angle phi.
SweepRate SweepRateFromHandleForce(double sqrt_F, double v, double cos_phi, double sin_phi,
                                   double l_i, double l_b, const BladeSlipParams& p);

}  // namespace crewsim::physics
