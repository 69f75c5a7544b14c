// SPDX-License-Identifier: MIT
#pragma once
// atan2 in double precision for the per-step aerodynamics: one division (two past 22.5 degrees)
// and a degree-9 polynomial in z^2, about a third of libm's instructions per call. Within 1e-15
// rad of the exact angle over the whole circle (fast_atan2d_test; about 2 ulp of pi), so it
// replaces libm where the physics needs full precision. The flight code's float fc::fast_atan2
// (4e-7 rad) serves the reported angles.
#include <cmath>
#include <numbers>

namespace sim {

/// atan2(y, x), rad, in [-pi, pi]. Zeros, infinities and NaN take libm's path (its conventions).
inline double fast_atan2d(double y, double x) {
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  const double hi = ax > ay ? ax : ay;
  if (!(hi > 0.0 && hi <= 1.7e308)) return std::atan2(y, x);  // 0, Inf, NaN
  const double lo = ax > ay ? ay : ax;
  double t = lo / hi;  // in [0, 1]
  double base = 0.0;
  constexpr double kTanPiOver8 = 0.41421356237309503;
  if (t > kTanPiOver8) {
    // atan(t) = pi/4 + atan((t - 1) / (t + 1)), the argument back within +-tan(pi/8).
    t = (t - 1.0) / (t + 1.0);
    base = std::numbers::pi / 4.0;
  }
  // atan(z) = z + z^3 P(z^2) on |z| <= tan(pi/8): least-squares fit of (atan(z) - z) / z^3
  // on Chebyshev nodes, exact rational arithmetic, rounded once.
  const double s = t * t;
  double p = 0.022764698438095823;
  p = p * s - 0.04484500817748665;
  p = p * s + 0.057367307397934456;
  p = p * s - 0.06649686949004717;
  p = p * s + 0.07691062986198667;
  p = p * s - 0.09090853047546762;
  p = p * s + 0.11111109653762398;
  p = p * s - 0.14285714266399452;
  p = p * s + 0.19999999999900456;
  p = p * s - 0.3333333333333325;
  double a = base + (t + t * s * p);
  if (ay > ax) a = std::numbers::pi / 2.0 - a;
  if (x < 0.0) a = std::numbers::pi - a;
  return std::signbit(y) ? -a : a;
}

}  // namespace sim
