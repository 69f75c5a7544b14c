// SPDX-License-Identifier: MIT
#include "sim/physics/aero_surface.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap_pi(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace

AeroCoefficients surface_coefficients(const SurfaceDef& s, double alpha, double delta) {
  const double a_abs = std::abs(alpha);
  AeroCoefficients c;
  if (a_abs <= s.alpha_stall_rad) {
    // Attached flow (the common case: no trigonometry).
    c.cl = s.cla * alpha;
    c.cd = s.cd0 + s.cda * a_abs;
    c.cm = s.cm0 + s.cma * alpha;
  } else {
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
  }
  c.cl += s.cl_delta * delta;
  c.cd += std::abs(s.cd_delta * delta);
  c.cm += s.cm_delta * delta;
  return c;
}

SurfaceLoad surface_load(const SurfaceDef& s, const Eigen::Vector3d& v_air, double rho, double delta) {
  SurfaceLoad out;
  const Eigen::Vector3d& f = s.forward_frd;
  const Eigen::Vector3d& u = s.up_frd;
  const Eigen::Vector3d span = f.cross(u);
  // Remove the spanwise component (Gazebo classic subtracted along the velocity instead).
  const Eigen::Vector3d v_ld = v_air - v_air.dot(span) * span;
  const double v2 = v_ld.squaredNorm();
  if (!(v2 > 1e-8)) return out;
  const double speed = std::sqrt(v2);
  const double alpha = wrap_pi(std::atan2(-v_ld.dot(u), v_ld.dot(f)) + s.alpha0_rad);
  const AeroCoefficients c = surface_coefficients(s, alpha, delta);
  const double qa = 0.5 * rho * v2 * s.area_m2;
  const Eigen::Vector3d drag_dir = -v_ld / speed;
  const Eigen::Vector3d lift_dir = drag_dir.cross(span);  // = up when the flow is along forward
  out.force_frd = qa * (c.cl * lift_dir + c.cd * drag_dir);
  out.couple_frd = qa * s.chord_m * c.cm * span;
  out.alpha_rad = alpha;
  return out;
}

}  // namespace sim
