// SPDX-License-Identifier: MIT
#pragma once
// Per-surface lift, drag and moment over the full angle-of-attack range, after PX4's fork of the
// Gazebo LiftDrag plugin, with its defects fixed:
//  - the velocity is projected into the lift-drag plane by removing its component along the span;
//  - alpha comes from atan2 over the full circle (fast_atan2d: libm's precision, fewer
//    instructions), and the "past 90 degrees" branch tests radians;
//  - there is a zero-lift drag CD0, and the deflection acts on lift, drag and moment;
//  - the moment is not forced to zero, and is a couple q A c CM about the span axis.
// Past stall, lift follows the post-stall line but never drops below the flat-plate value, and
// drag rises to the flat-plate 2 sin^2(alpha) (v1.10's negative cda_stall would make it fall).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "sim/physics/airframe.hpp"
#include "sim/physics/fast_atan2d.hpp"

namespace sim {

struct AeroCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;
};

namespace detail {
/// Past stall (either sign): the post-stall lines floored by the flat plate; no deflection terms.
AeroCoefficients stalled_coefficients(const SurfaceDef& s, double alpha_rad);
}  // namespace detail

/// Coefficients at an effective angle of attack (alpha0 included), rad in (-pi, pi], and a flap
/// deflection, rad.
inline AeroCoefficients surface_coefficients(const SurfaceDef& s, double alpha_rad,
                                             double delta_rad) {
  AeroCoefficients c;
  if (std::abs(alpha_rad) <= s.alpha_stall_rad) {
    // Attached flow (the common case: no trigonometry).
    c.cl = s.cla * alpha_rad;
    c.cd = s.cd0 + s.cda * std::abs(alpha_rad);
    c.cm = s.cm0 + s.cma * alpha_rad;
  } else {
    c = detail::stalled_coefficients(s, alpha_rad);
  }
  c.cl += s.cl_delta * delta_rad;
  c.cd += std::abs(s.cd_delta * delta_rad);
  c.cm += s.cm_delta * delta_rad;
  return c;
}

struct SurfaceLoad {
  Eigen::Vector3d force_frd = Eigen::Vector3d::Zero();   ///< N, body axes, acts at the cp
  Eigen::Vector3d couple_frd = Eigen::Vector3d::Zero();  ///< N m, body axes, pure moment
  double alpha_rad = 0.0;                                ///< effective angle of attack
};

/// Load on a surface whose cp moves through the air at `v_air_frd` (cp velocity minus wind, body
/// axes, m/s), at air density `rho` (kg/m^3), with flap deflection `delta_rad`. `span_frd` is
/// forward x up (unit: check_airframe makes them perpendicular unit vectors), passed in so a
/// caller stepping many times forms it once.
inline SurfaceLoad surface_load(const SurfaceDef& s, const Eigen::Vector3d& span_frd,
                                const Eigen::Vector3d& v_air_frd, double rho, double delta_rad) {
  SurfaceLoad out;
  // Remove the spanwise component (Gazebo classic subtracted along the velocity instead).
  const Eigen::Vector3d v_ld = v_air_frd - v_air_frd.dot(span_frd) * span_frd;
  const double v2 = v_ld.squaredNorm();
  if (!(v2 > 1e-8)) return out;
  double alpha = fast_atan2d(-v_ld.dot(s.up_frd), v_ld.dot(s.forward_frd)) + s.alpha0_rad;
  while (alpha > std::numbers::pi) alpha -= 2.0 * std::numbers::pi;
  while (alpha <= -std::numbers::pi) alpha += 2.0 * std::numbers::pi;
  const AeroCoefficients c = surface_coefficients(s, alpha, delta_rad);
  const double qa = 0.5 * rho * v2 * s.area_m2;
  const Eigen::Vector3d drag_dir = v_ld * (-1.0 / std::sqrt(v2));
  const Eigen::Vector3d lift_dir = drag_dir.cross(span_frd);  // = up when the flow is along forward
  out.force_frd = qa * (c.cl * lift_dir + c.cd * drag_dir);
  out.couple_frd = (qa * s.chord_m * c.cm) * span_frd;
  out.alpha_rad = alpha;
  return out;
}

/// As above, forming the span axis.
inline SurfaceLoad surface_load(const SurfaceDef& s, const Eigen::Vector3d& v_air_frd, double rho,
                                double delta_rad) {
  return surface_load(s, s.forward_frd.cross(s.up_frd), v_air_frd, rho, delta_rad);
}

}  // namespace sim
