// Frames, sign conventions and physical constants shared by every physics model.
//
// World frame W (the paper's (O_w, X, Y, Z)): origin on the still-water plane,
//   X horizontal in the direction the boat travels, Y vertical up, Z = X x Y
//   (to starboard). Fixed, inertial.
// Hull frame H (the paper's (H, x, y, z)): origin at the hull centre of gravity H,
//   x along the seat rail toward the BOW (the direction of travel), y up when
//   the hull is level, z = x x y (to starboard). Pitch psi is the rotation of H
//   about Z: psi > 0 raises the bow. Eq. (22): p_IJ_W = R_Z(psi) p_IJ_H.
//
// Departure from the paper: the paper points x toward the stern while X points
// in the surge direction, which makes eq. (12) negative; we point both forward
// (docs/model.md, "Departures"). Rowers face the stern (-x).
//
// Monogram names (Drake): p_AB_F is the position of point B relative to point A
// expressed in frame F; v_ and a_ are its first and second time derivatives
// *in the hull frame* unless the suffix says W. Units are SI throughout.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace crewsim::physics {

using Vector2 = Eigen::Vector2d;  // planar (x, y) vector
using Vector3 = Eigen::Vector3d;  // (x, y, z) vector

/// Standard gravity, m/s^2.
inline constexpr double kGravity = 9.80665;

/// Rotation of a planar vector by angle psi about z (Appendix B, R_{z,psi}).
inline Vector2 RotateZ(double psi, const Vector2& v) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// z-component of the planar cross product a x b.
inline double Cross2(const Vector2& a, const Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// e_z x v for planar v: rotates v by +90 degrees.
inline Vector2 PerpZ(const Vector2& v) { return {-v.y(), v.x()}; }

inline constexpr double kPi = 3.14159265358979323846;

/// sin and cos of x together, for the right-hand side's oar, trunk and pitch
/// angles (|x| <= 1.6 rad: a Taylor series of x/2 to degree 16, error below
/// 2e-16, then the double-angle formulas; beyond that range, libm). A few
/// times cheaper than libm's sincos, which was the largest single cost of the
/// crew-boat right-hand side.
inline void SinCos(double x, double* s, double* c) {
  if (!(x >= -1.6 && x <= 1.6)) {
    *s = std::sin(x);
    *c = std::cos(x);
    return;
  }
  const double h = 0.5 * x, h2 = h * h;
  // sin h = h (1 - h^2/3! + h^4/5! - ...), cos h = 1 - h^2/2! + h^4/4! - ...
  const double sh =
      h * (1.0 + h2 * (-1.0 / 6 + h2 * (1.0 / 120 + h2 * (-1.0 / 5040 + h2 * (1.0 / 362880 +
           h2 * (-1.0 / 39916800 + h2 * (1.0 / 6227020800.0 + h2 * (-1.0 / 1307674368000.0))))))));
  const double ch =
      1.0 + h2 * (-0.5 + h2 * (1.0 / 24 + h2 * (-1.0 / 720 + h2 * (1.0 / 40320 + h2 * (-1.0 / 3628800 +
            h2 * (1.0 / 479001600.0 + h2 * (-1.0 / 87178291200.0 + h2 * (1.0 / 20922789888000.0))))))));
  *s = 2.0 * sh * ch;
  *c = (ch - sh) * (ch + sh);
}
inline constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

}  // namespace crewsim::physics
