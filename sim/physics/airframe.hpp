// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shared/core/actuator.hpp"

namespace sim {

/// One lifting surface. Geometry in body FRD axes, metres from the CG. Angles in radians.
/// Coefficient law: sim/physics/aero_surface.hpp.
struct SurfaceDef {
  std::string name;
  double area_m2 = 0.0;
  double chord_m = 0.0;                                    ///< mean chord, the moment's length
  Eigen::Vector3d cp_frd = Eigen::Vector3d::Zero();        ///< centre of pressure, m, FRD
  Eigen::Vector3d forward_frd = Eigen::Vector3d::UnitX();  ///< chord line, leading edge ahead
  Eigen::Vector3d up_frd = -Eigen::Vector3d::UnitZ();  ///< direction of positive lift at alpha 0
  double alpha0_rad = 0.0;  ///< incidence (and camber) added to the geometric angle of attack
  double cla = 0.0;         ///< lift slope, 1/rad
  double alpha_stall_rad = 0.0;
  double cla_stall = 0.0;        ///< lift slope past stall, 1/rad (negative)
  double cd0 = 0.0;              ///< zero-lift drag
  double cda = 0.0;              ///< drag slope in |alpha|, 1/rad
  double cda_stall = 0.0;        ///< drag slope past stall, 1/rad
  double cm0 = 0.0;              ///< moment about the span axis at the cp
  double cma = 0.0;              ///< 1/rad
  double plate_cl_factor = 0.7;  ///< flat plate: CL = factor * 2 sin(a) cos(a)
  double cl_delta = 0.0;         ///< lift per radian of deflection (trailing edge toward -up = +)
  double cd_delta = 0.0;         ///< drag per |radian| of deflection
  double cm_delta = 0.0;         ///< moment per radian of deflection
  std::optional<fc::Actuator> actuator;  ///< which servo moves this surface's flap, if any
  double actuator_sign = 1.0;  ///< deflection = sign * servo angle (maps the project convention)
};

/// A servo: deflection limit and slew rate. +1 command = +limit_rad.
struct ServoDef {
  double limit_rad = 0.53;
  double rate_rad_s = 8.0;
};

/// Propeller on a motor: T = k w^2 * clamp(1 - |V|/v_zero_thrust, 0, 1) along the thrust axis.
struct PropellerDef {
  Eigen::Vector3d position_frd{0.3, 0.0, 0.0};
  Eigen::Vector3d axis_frd = Eigen::Vector3d::UnitX();
  double thrust_coeff = 8.54858e-6;  ///< k, N/(rad/s)^2
  double max_rate_rad_s = 3500.0;
  double zero_thrust_speed_m_s = 25.0;
  double tau_up_s = 0.0125;
  double tau_down_s = 0.025;
  double moment_coeff = 0.01;  ///< reaction torque = -coeff * T about the axis, N m per N
};

/// Ground contact: a box under the CG (FRD offset of its centre) and its friction.
struct ContactDef {
  Eigen::Vector3d box_size_m{0.8, 0.3, 0.1};
  Eigen::Vector3d box_offset_frd{0.0, 0.0, 0.05};
  double friction = 0.1;             ///< Coulomb mu (a skid or launch rail)
  double crash_speed_m_s = 5.0;      ///< touching the ground faster than this is a crash, unless
                                     ///< the sink rate is at most crash_sink_rate_m_s (a landing)
  double crash_tilt_rad = 0.8;       ///< touching the ground tilted more than this is a crash
  double crash_sink_rate_m_s = 2.0;  ///< a level touch sinking no faster than this is a landing
  double crash_ground_speed_m_s = 20.0;  ///< ... and no faster than this over the ground
  double crash_bank_rad = 0.34906585;    ///< ... and banked no more than this (20 deg)
};

/// Everything the physics needs to know about an airframe. Loaded from a JSON file
/// (sim/airframes/*.json, see airframe_loader.hpp) or the built-in default below.
struct Airframe {
  std::string name;
  double mass_kg = 0.0;
  double ixx = 0.0, iyy = 0.0, izz = 0.0, ixy = 0.0, ixz = 0.0, iyz = 0.0;  ///< kg m^2, FRD
  std::vector<SurfaceDef> surfaces;
  /// Servos of the four surfaces AIL_L, AIL_R, ELE, RUD, indexed by fc::Actuator (THR unused).
  std::array<ServoDef, fc::kActuatorCount> servos{};
  PropellerDef propeller;
  ContactDef contact;
};

/// The small plane of PX4 v1.10's Gazebo SITL, with the documented additions (README in
/// sim/airframes): CD0, a chord for moments, a rudder on the fin, and a flap drag/moment.
Airframe default_airframe();

}  // namespace sim
