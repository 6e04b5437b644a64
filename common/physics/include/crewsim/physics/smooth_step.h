// Smooth transition functions with analytic derivatives, for the synthetic
// rower's stroke kinematics (smooth inside each phase, so no integration step
// sees a kink; phases meet at integrator restarts).
#pragma once

namespace crewsim::physics {

/// Value and first two derivatives of a scalar function of one variable.
struct Jet {
  double f = 0.0;    ///< value
  double df = 0.0;   ///< first derivative
  double ddf = 0.0;  ///< second derivative
};

/// Smoothstep transition from a to b driven by a warped progress w(u):
///   f = a + (b - a) (3 w^2 - 2 w^3),
/// with w = 1 - (1 - u)^2 (kEarly: leaves u = 0 with speed, turning round
/// there with finite acceleration; arrives at u = 1 with zero rate and
/// acceleration) or w = u^2 (kLate: the mirror image). Polynomial, so smooth
/// inside (0, 1) and free of trigonometric calls on the hot path.
enum class Warp { kEarly, kLate };

inline Jet WarpedBlend(double a, double b, double u, Warp warp) {
  u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
  double w, dw, ddw;
  if (warp == Warp::kEarly) {
    w = 1.0 - (1.0 - u) * (1.0 - u);
    dw = 2.0 * (1.0 - u);
    ddw = -2.0;
  } else {
    w = u * u;
    dw = 2.0 * u;
    ddw = 2.0;
  }
  const double C = w * w * (3.0 - 2.0 * w), dC = 6.0 * w * (1.0 - w), ddC = 6.0 - 12.0 * w;
  const double d = b - a;
  return {a + d * C, d * dC * dw, d * (ddC * dw * dw + dC * ddw)};
}

}  // namespace crewsim::physics
