// SPDX-License-Identifier: MIT
#pragma once
// The one place where ODE's frames meet the aircraft's. ODE is z-up: we use NWU for the world
// (x north, y west, z up) and FLU for the body (x forward, y left, z up). The aircraft code uses
// NED/FRD. Both pairs differ by the same 180-degree rotation about x, F = diag(1, -1, -1), so
// vectors flip y and z, and R_ned_frd = F * R_nwu_flu * F (a quaternion keeps w, x and negates y,
// z).
#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sim::ode_frame {

/// FRD/NED vector -> FLU/NWU vector (the map is its own inverse).
inline Eigen::Vector3d flip(const Eigen::Vector3d& v) {
  return {v.x(), -v.y(), -v.z()};
}

inline Eigen::Vector3d from_ode(const dReal* v) {
  return flip(Eigen::Vector3d(v[0], v[1], v[2]));
}

/// Attitude FRD->NED from ODE's body quaternion FLU->NWU (ODE order w, x, y, z).
inline Eigen::Quaterniond attitude_from_ode(const dReal* q) {
  return Eigen::Quaterniond(q[0], q[1], -q[2], -q[3]).normalized();
}

/// ODE body quaternion (w, x, y, z) from an FRD->NED attitude.
inline void attitude_to_ode(const Eigen::Quaterniond& q_nb, dQuaternion out) {
  out[0] = q_nb.w();
  out[1] = q_nb.x();
  out[2] = -q_nb.y();
  out[3] = -q_nb.z();
}

/// Rotation FRD->NED from ODE's body rotation FLU->NWU (dBodyGetRotation: 3x4, row-major):
/// R_nb = F R F, i.e. entry (i, j) changes sign when exactly one of i, j is y or z.
inline Eigen::Matrix3d rotation_from_ode(const dReal* r) {
  Eigen::Matrix3d m;
  m << r[0], -r[1], -r[2], -r[4], r[5], r[6], -r[8], r[9], r[10];
  return m;
}

inline void set_position_ned(dBodyID b, const Eigen::Vector3d& p_ned) {
  const Eigen::Vector3d p = flip(p_ned);
  dBodySetPosition(b, p.x(), p.y(), p.z());
}
inline void set_velocity_ned(dBodyID b, const Eigen::Vector3d& v_ned) {
  const Eigen::Vector3d v = flip(v_ned);
  dBodySetLinearVel(b, v.x(), v.y(), v.z());
}
/// Body angular rate, given FRD in rad/s (ODE stores it in world axes).
inline void set_rates_frd(dBodyID b, const Eigen::Quaterniond& q_nb, const Eigen::Vector3d& w_frd) {
  const Eigen::Vector3d w = flip(q_nb * w_frd);
  dBodySetAngularVel(b, w.x(), w.y(), w.z());
}

inline Eigen::Vector3d position_ned(dBodyID b) {
  return from_ode(dBodyGetPosition(b));
}
inline Eigen::Vector3d velocity_ned(dBodyID b) {
  return from_ode(dBodyGetLinearVel(b));
}
/// Body-axes force (FRD, N) at the CG.
inline void add_force_frd(dBodyID b, const Eigen::Vector3d& f_frd) {
  const Eigen::Vector3d f = flip(f_frd);
  dBodyAddRelForce(b, f.x(), f.y(), f.z());
}
/// Body-axes torque (FRD, N m).
inline void add_torque_frd(dBodyID b, const Eigen::Vector3d& m_frd) {
  const Eigen::Vector3d m = flip(m_frd);
  dBodyAddRelTorque(b, m.x(), m.y(), m.z());
}
/// Body-fixed offset of a collision geometry (FRD, m from the CG).
inline void set_geom_offset_frd(dGeomID g, const Eigen::Vector3d& p_frd) {
  const Eigen::Vector3d p = flip(p_frd);
  dGeomSetOffsetPosition(g, p.x(), p.y(), p.z());
}
/// Full inertia tensor given about FRD axes, expressed about FLU (products of inertia in y, z
/// flip).
inline void set_mass_frd(dMass* m, double mass_kg, double ixx, double iyy, double izz, double ixy,
                         double ixz, double iyz) {
  dMassSetParameters(m, mass_kg, 0.0, 0.0, 0.0, ixx, iyy, izz, -ixy, -ixz, iyz);
}

}  // namespace sim::ode_frame
