// SPDX-License-Identifier: MIT
#include "sim/physics/aero_surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim::detail {

AeroCoefficients stalled_coefficients(const SurfaceDef& s, double alpha) {
  constexpr double kPi = std::numbers::pi;
  const double a_abs = std::abs(alpha);
  AeroCoefficients c;
  const double sign = alpha < 0.0 ? -1.0 : 1.0;
  const double sin_a = std::sin(alpha);
  const double cos_a = std::cos(alpha);
  const double plate_cl = s.plate_cl_factor * 2.0 * sin_a * cos_a;
  if (a_abs <= kPi / 2.0) {
    // Post-stall line, floored by the flat plate (the two meet again by 90 degrees).
    const double line = s.cla * s.alpha_stall_rad + s.cla_stall * (a_abs - s.alpha_stall_rad);
    c.cl = sign * std::max(line, sign * plate_cl);
  } else {
    c.cl = plate_cl;  // reversed flow: the surface is a flat plate
  }
  const double line_cd = s.cda * s.alpha_stall_rad + s.cda_stall * (a_abs - s.alpha_stall_rad);
  c.cd = s.cd0 + std::max(line_cd, 2.0 * sin_a * sin_a);
  // Past stall the flat plate's centre of pressure moves aft of the quarter chord
  // (-0.5 sin(alpha) about it); continuous with the linear law at stall.
  const double a_lin = sign * s.alpha_stall_rad;
  c.cm = s.cm0 + s.cma * a_lin - 0.5 * (sin_a - std::sin(a_lin));
  return c;
}

}  // namespace sim::detail
