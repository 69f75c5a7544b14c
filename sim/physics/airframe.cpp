// SPDX-License-Identifier: MIT
#include "sim/physics/airframe.hpp"

namespace sim {
namespace {

// Shared by all four surfaces of PX4 v1.10's Gazebo plane.sdf.
SurfaceDef v110_surface() {
  SurfaceDef s;
  s.cla = 4.752798721;
  s.alpha_stall_rad = 0.3391428111;
  s.cla_stall = -3.85;
  s.cda = 0.6417112299;
  s.cda_stall = -0.9233984055;
  s.cd0 = 0.02;  // v1.10 has no zero-lift drag; 0.02 is a typical small-airframe surface value
  s.plate_cl_factor = 0.7;
  return s;
}

}  // namespace

Airframe default_airframe() {
  Airframe a;
  a.name = "px4_v1.10_plane";
  a.mass_kg = 1.5;
  a.ixx = 0.197563;
  a.iyy = 0.1458929;
  a.izz = 0.1477;

  // Wings: v1.10 cp (-0.05, +-0.3, 0.05) FLU -> FRD; 0.12 m^2 on a 0.6 m half span -> 0.2 m chord.
  // Each carries its aileron (v1.10's elevon joint, |rad_to_cl| 0.5).
  for (const double side : {-1.0, 1.0}) {
    SurfaceDef w = v110_surface();
    w.name = side < 0.0 ? "left_wing" : "right_wing";
    w.area_m2 = 0.12;
    w.chord_m = 0.2;
    w.cp_frd = {-0.05, 0.3 * side, -0.05};
    w.up_frd = {0.0, 0.0, -1.0};
    w.alpha0_rad = 0.05984281113;
    w.cl_delta = 0.5;
    w.cd_delta = 0.1;   // v1.10: none ("TODO: also change cm and cd"); a plain flap's extra drag
    w.cm_delta = -0.1;  // trailing edge down pitches the section nose down
    w.actuator = side < 0.0 ? fc::Actuator::AilL : fc::Actuator::AilR;
    // Positive AIL_L lowers the left trailing edge (more lift); positive AIL_R raises the right.
    w.actuator_sign = side < 0.0 ? 1.0 : -1.0;
    a.surfaces.push_back(w);
  }

  // Horizontal tail: v1.10's elevator is an all-moving 0.01 m^2 surface at x = -0.5, a0 = -0.2,
  // |rad_to_cl| 4.0. Positive ELE raises the trailing edge: less tail lift, nose up.
  SurfaceDef e = v110_surface();
  e.name = "elevator";
  e.area_m2 = 0.01;
  e.chord_m = 0.1;
  e.cp_frd = {-0.5, 0.0, 0.0};
  e.up_frd = {0.0, 0.0, -1.0};
  e.alpha0_rad = -0.2;
  e.cl_delta = 4.0;
  e.cd_delta = 0.1;
  e.actuator = fc::Actuator::Ele;
  e.actuator_sign = -1.0;
  a.surfaces.push_back(e);

  // Fin: v1.10 has it unactuated (+-0.01 rad joint); the later plane.sdf gives it a rudder with
  // rad_to_cl 0.8 over +-0.53 rad, which the paper's RUD actuator needs. Lift "up" is to the left,
  // so a trailing edge deflected right (positive RUD) pushes the tail left: nose right.
  SurfaceDef f = v110_surface();
  f.name = "rudder";
  f.area_m2 = 0.02;
  f.chord_m = 0.15;
  f.cp_frd = {-0.5, 0.0, -0.05};
  f.up_frd = {0.0, -1.0, 0.0};
  f.alpha0_rad = 0.0;
  f.cl_delta = 0.8;
  f.cd_delta = 0.1;
  f.actuator = fc::Actuator::Rud;
  f.actuator_sign = 1.0;
  a.surfaces.push_back(f);

  for (ServoDef& s : a.servos) s = ServoDef{0.53, 8.0};
  return a;
}

}  // namespace sim
