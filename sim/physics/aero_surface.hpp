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

/// A surface's load in its own axes: the forces along forward_frd and up_frd (lift and drag
/// both lie in that plane) and the couple about the span axis forward x up.
struct PlaneLoad {
  double force_forward = 0.0;  ///< N, along forward_frd, acts at the cp
  double force_up = 0.0;       ///< N, along up_frd, acts at the cp
  double couple_span = 0.0;    ///< N m, about forward x up, pure moment
  double alpha_rad = 0.0;      ///< effective angle of attack
};

/// Load on a surface whose cp moves through the air at `u_forward` along forward_frd and `u_up`
/// along up_frd (m/s; the spanwise component carries no load), at air density `rho` (kg/m^3),
/// with flap deflection `delta_rad`. The flow in the lift-drag plane is u_f f + u_u u with speed
/// V; drag acts along -(u_f f + u_u u) / V and lift along (drag direction) x span =
/// (u_f u - u_u f) / V, which gives the two components below with q A / V = rho A V / 2.
inline PlaneLoad surface_plane_load(const SurfaceDef& s, double u_forward, double u_up, double rho,
                                    double delta_rad) {
  PlaneLoad out;
  const double v2 = u_forward * u_forward + u_up * u_up;
  if (!(v2 > 1e-8)) return out;
  double alpha = fast_atan2d(-u_up, u_forward) + s.alpha0_rad;
  while (alpha > std::numbers::pi) alpha -= 2.0 * std::numbers::pi;
  while (alpha <= -std::numbers::pi) alpha += 2.0 * std::numbers::pi;
  const AeroCoefficients c = surface_coefficients(s, alpha, delta_rad);
  const double half_rho_area = 0.5 * rho * s.area_m2;
  const double k = half_rho_area * std::sqrt(v2);  // q A / V
  out.force_forward = k * (-c.cl * u_up - c.cd * u_forward);
  out.force_up = k * (c.cl * u_forward - c.cd * u_up);
  out.couple_span = half_rho_area * v2 * s.chord_m * c.cm;
  out.alpha_rad = alpha;
  return out;
}

struct SurfaceLoad {
  Eigen::Vector3d force_frd = Eigen::Vector3d::Zero();   ///< N, body axes, acts at the cp
  Eigen::Vector3d couple_frd = Eigen::Vector3d::Zero();  ///< N m, body axes, pure moment
  double alpha_rad = 0.0;                                ///< effective angle of attack
};

/// Load on a surface whose cp moves through the air at `v_air_frd` (cp velocity minus wind, body
/// axes, m/s), at air density `rho` (kg/m^3), with flap deflection `delta_rad`, in body axes.
/// `span_frd` is forward x up (unit: check_airframe makes them perpendicular unit vectors).
/// Projecting onto forward and up removes the spanwise component (Gazebo classic subtracted
/// along the velocity instead).
inline SurfaceLoad surface_load(const SurfaceDef& s, const Eigen::Vector3d& span_frd,
                                const Eigen::Vector3d& v_air_frd, double rho, double delta_rad) {
  const PlaneLoad p =
      surface_plane_load(s, v_air_frd.dot(s.forward_frd), v_air_frd.dot(s.up_frd), rho, delta_rad);
  SurfaceLoad out;
  out.force_frd = p.force_forward * s.forward_frd + p.force_up * s.up_frd;
  out.couple_frd = p.couple_span * span_frd;
  out.alpha_rad = p.alpha_rad;
  return out;
}

/// As above, forming the span axis.
inline SurfaceLoad surface_load(const SurfaceDef& s, const Eigen::Vector3d& v_air_frd, double rho,
                                double delta_rad) {
  return surface_load(s, s.forward_frd.cross(s.up_frd), v_air_frd, rho, delta_rad);
}

}  // namespace sim
