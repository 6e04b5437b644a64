// Smooth transition functions with analytic derivatives, used to build stroke
// kinematics that are continuous in position, velocity and acceleration where
// phases meet (so the ODE right-hand side stays continuous at catch and finish).
#pragma once

namespace crewsim::physics {

/// Value and first two derivatives of a scalar function of one variable.
struct Jet {
  double f = 0.0;    ///< value
  double df = 0.0;   ///< first derivative
  double ddf = 0.0;  ///< second derivative
};

/// Quintic "smootherstep" on [u0, u1]: 0 before u0, 1 after u1,
/// 6x^5 - 15x^4 + 10x^3 between, with x = (u - u0)/(u1 - u0). Its first and
/// second derivatives vanish at both ends. Derivatives are with respect to u.
inline Jet SmootherStep(double u, double u0, double u1) {
  if (u <= u0) return {0.0, 0.0, 0.0};
  if (u >= u1) return {1.0, 0.0, 0.0};
  const double w = 1.0 / (u1 - u0);
  const double x = (u - u0) * w;
  const double x2 = x * x;
  return {x2 * x * (10.0 + x * (-15.0 + 6.0 * x)),
          30.0 * x2 * (1.0 - x) * (1.0 - x) * w,
          60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) * w * w};
}

/// a + (b - a) * SmootherStep(u; u0, u1), with derivatives.
inline Jet Blend(double a, double b, double u, double u0, double u1) {
  const Jet s = SmootherStep(u, u0, u1);
  const double d = b - a;
  return {a + d * s.f, d * s.df, d * s.ddf};
}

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

/// Which end of a SmoothTrapezoid starts (or stops) abruptly.
enum class RampEnds {
  kSmoothBoth,  ///< rate and acceleration vanish at both ends
  kSharpStart,  ///< rate vanishes at u0 but the acceleration does not (a turnaround)
  kSharpEnd,    ///< rate vanishes at u1 but the acceleration does not
};

/// A "smooth trapezoid" transition on [u0, u1] from a to b: the rate ramps up
/// over the first fraction `ramp` of the interval, holds, and ramps down over
/// the last `ramp` (0 < ramp <= 0.5), as a rower's slide moves at a nearly
/// steady speed between short accelerations. A smooth ramp is a cubic
/// smoothstep in the rate (zero acceleration at the end); a sharp ramp is
/// 2q - q^2 (the rate starts with a finite slope: the seat turns round at the
/// catch instead of resting there). Peak rate over mean rate: 1/(1 - ramp)
/// smooth-smooth, 1/(1 - 5 ramp/6) with one sharp end (1.33 for ramp = 0.3).
inline Jet SmoothTrapezoid(double a, double b, double u, double u0, double u1, double ramp,
                           RampEnds ends = RampEnds::kSmoothBoth) {
  if (u <= u0) return {a, 0.0, 0.0};
  if (u >= u1) return {b, 0.0, 0.0};
  const double w = 1.0 / (u1 - u0);
  const double x = (u - u0) * w;
  // Area under the rate shape of each ramp: smooth a/2, sharp 2a/3.
  const bool sharp0 = ends == RampEnds::kSharpStart, sharp1 = ends == RampEnds::kSharpEnd;
  const double area0 = ramp * (sharp0 ? 2.0 / 3.0 : 0.5);
  const double area1 = ramp * (sharp1 ? 2.0 / 3.0 : 0.5);
  const double total = area0 + (1.0 - 2.0 * ramp) + area1;
  // Rate shape r(q) on a ramp, q = distance from the end in ramp units, its
  // integral I(q) from 0 and derivative dr/dq.
  auto shape = [](double q, bool sharp, double* r, double* I, double* dr) {
    if (sharp) {
      *r = q * (2.0 - q);
      *I = q * q * (1.0 - q / 3.0);
      *dr = 2.0 - 2.0 * q;
    } else {
      *r = q * q * (3.0 - 2.0 * q);
      *I = q * q * q * (1.0 - 0.5 * q);
      *dr = 6.0 * q * (1.0 - q);
    }
  };
  double R = 0.0, r = 0.0, dr = 0.0, I = 0.0, dq = 0.0;  // position, rate, d rate / dx
  if (x < ramp) {
    shape(x / ramp, sharp0, &r, &I, &dq);
    R = ramp * I;
    dr = dq / ramp;
  } else if (x > 1.0 - ramp) {
    shape((1.0 - x) / ramp, sharp1, &r, &I, &dq);
    R = total - ramp * I;
    dr = -dq / ramp;
  } else {
    R = area0 + (x - ramp);
    r = 1.0;
  }
  const double d = (b - a) / total;
  return {a + d * R, d * r * w, d * dr * w * w};
}

}  // namespace crewsim::physics
