// SPDX-License-Identifier: MIT
#pragma once
// Per-surface lift, drag and moment over the full angle-of-attack range, after PX4's fork of the
// Gazebo LiftDrag plugin, with its defects fixed (reference/design-notes.md 5.2):
//  - the velocity is projected into the lift-drag plane by removing its component along the span;
//  - alpha comes from atan2 over the full circle, and the "past 90 degrees" branch tests radians;
//  - there is a zero-lift drag CD0, and the deflection acts on lift, drag and moment;
//  - the moment is not forced to zero, and is a couple q A c CM about the span axis.
// Past stall, lift follows the post-stall line but never drops below the flat-plate value, and
// drag rises to the flat-plate 2 sin^2(alpha) (v1.10's negative cda_stall would make it fall).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/physics/airframe.hpp"

namespace sim {

struct AeroCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;
};

/// Coefficients at an effective angle of attack (alpha0 included), rad in (-pi, pi], and a flap
/// deflection, rad.
AeroCoefficients surface_coefficients(const SurfaceDef& s, double alpha_rad, double delta_rad);

struct SurfaceLoad {
  Eigen::Vector3d force_frd = Eigen::Vector3d::Zero();   ///< N, body axes, acts at the cp
  Eigen::Vector3d couple_frd = Eigen::Vector3d::Zero();  ///< N m, body axes, pure moment
  double alpha_rad = 0.0;                                ///< effective angle of attack
};

/// Load on a surface whose cp moves through the air at `v_air_frd` (cp velocity minus wind, body
/// axes, m/s), at air density `rho` (kg/m^3), with flap deflection `delta_rad`.
SurfaceLoad surface_load(const SurfaceDef& s, const Eigen::Vector3d& v_air_frd, double rho,
                         double delta_rad);

}  // namespace sim
