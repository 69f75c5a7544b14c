// SPDX-License-Identifier: MIT
#pragma once
#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

#include "shared/core/actuator.hpp"
#include "sim/physics/airframe.hpp"
#include "sim/physics/airframe_check.hpp"
#include "sim/physics/propeller.hpp"
#include "sim/physics/servo.hpp"
#include "sim/physics/truth_state.hpp"

namespace sim {

/// Where and how the aircraft starts.
struct InitialState {
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();         ///< m; z = 0 puts it on the ground
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  ///< FRD -> NED
  Eigen::Vector3d vel_ned = Eigen::Vector3d::Zero();         ///< m/s
  Eigen::Vector3d rates_frd = Eigen::Vector3d::Zero();       ///< rad/s
  std::array<double, fc::kActuatorCount> surfaces_rad{};     ///< initial servo angles
  double rotor_throttle = 0.0;                               ///< initial rotor speed as throttle
};

enum class GroundEvent : std::uint8_t { None, Touchdown, Crash };

/// The aircraft at its first ground contact after being airborne (what the crash rule judged).
struct GroundContact {
  double speed_m_s = 0.0;         ///< |v|, m/s
  double ground_speed_m_s = 0.0;  ///< horizontal, m/s
  double sink_m_s = 0.0;          ///< down, m/s
  double bank_rad = 0.0;          ///< |roll|, rad
  double tilt_rad = 0.0;          ///< body z axis from the vertical, rad
};

/// One rigid body on ODE (dWorldStep, body origin = CG, full inertia, finite rotation mode,
/// gyroscopic term on, no ODE damping), with per-surface aerodynamics at each centre of pressure
/// (formed from one body-frame state per step and handed to ODE as one force and one torque about
/// the CG), a propeller, servos, and a box touching a ground plane.
class AircraftModel {
 public:
  /// Throws std::invalid_argument for an airframe outside its physical ranges (check_airframe).
  AircraftModel(const Airframe& airframe, double home_alt_msl_m = 0.0);
  ~AircraftModel();
  AircraftModel(const AircraftModel&) = delete;
  AircraftModel& operator=(const AircraftModel&) = delete;

  /// Places the aircraft; a position with z >= -(contact height) is lifted onto the ground.
  void reset(const InitialState& s);

  /// Extra force at the CG for the next steps (a catapult), N, body FRD.
  void set_external_force_frd(const Eigen::Vector3d& f) { external_force_frd_ = f; }

  /// Advances by dt_s with the given actuator commands (project convention) in air moving at
  /// `wind_ned` (m/s). Returns false once a load or the state has become non-finite (a fault:
  /// the model stops and keeps the last finite state; nothing non-finite reaches ODE's inputs).
  bool step(const fc::ActuatorCommands& cmd, const Eigen::Vector3d& wind_ned, double dt_s,
            std::uint64_t time_us);

  /// Largest error of TruthState::alpha_rad and beta_rad against the exact angles of the
  /// reported air velocity, rad (float arithmetic; aircraft_model_test checks it).
  static constexpr double kReportedAngleErrorRad = 1e-6;

  const TruthState& truth() const { return truth_; }
  const Airframe& airframe() const { return airframe_; }
  /// Current servo angles, rad (THR entry: rotor speed / max).
  std::array<double, fc::kActuatorCount> actuator_state() const;
  /// Height of the CG above the ground when resting level on the contact box, m.
  double rest_height_m() const;
  /// Latched at the first ground contact after the aircraft has been airborne.
  GroundEvent ground_event() const { return ground_event_; }
  /// Valid once ground_event() is not None.
  const GroundContact& ground_contact() const { return ground_contact_; }
  bool faulted() const { return faulted_; }
  /// Steps refused because a force or torque was non-finite (never handed to ODE).
  std::uint32_t nonfinite_loads() const { return nonfinite_loads_; }
  /// Steps after which ODE's state was non-finite (the last finite truth is kept).
  std::uint32_t nonfinite_states() const { return nonfinite_states_; }

  /// Total mechanical energy (potential + translational + rotational), J, zero-wind reference.
  double total_energy_j() const;

 private:
  void collide();
  /// NED vector -> FRD with the current attitude (R_nb^T v, as three column dot products).
  Eigen::Vector3d to_body(const Eigen::Vector3d& v_ned) const {
    return {r_nb_.col(0).dot(v_ned), r_nb_.col(1).dot(v_ned), r_nb_.col(2).dot(v_ned)};
  }
  void update_truth(const Eigen::Vector3d& wind_ned, double dt_s, std::uint64_t time_us);
  static void near_callback(void* data, dGeomID a, dGeomID b);

  Airframe airframe_;
  double home_alt_msl_m_;
  /// ODE's own self-threaded implementation, given to the world explicitly (see the constructor).
  dThreadingImplementationID threading_ = nullptr;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dBodyID body_ = nullptr;
  dGeomID ground_ = nullptr;
  dGeomID box_ = nullptr;
  std::array<Servo, fc::kActuatorCount> servos_{};
  Propeller propeller_;
  Eigen::Vector3d external_force_frd_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_vel_ned_ = Eigen::Vector3d::Zero();
  TruthState truth_;
  /// truth_'s attitude as a rotation FRD->NED.
  Eigen::Matrix3d r_nb_ = Eigen::Matrix3d::Identity();
  /// Each surface's span axis, forward x up (check_airframe bounds the count).
  std::array<Eigen::Vector3d, AirframeLimits::kMaxSurfaces> spans_{};
  double density_alt_m_ = -1e9;
  double contact_radius_m_ = 1.0;
  int contact_count_ = 0;
  bool airborne_ = false;
  GroundEvent ground_event_ = GroundEvent::None;
  GroundContact ground_contact_;
  bool faulted_ = false;
  std::uint32_t nonfinite_loads_ = 0;
  std::uint32_t nonfinite_states_ = 0;
};

}  // namespace sim
