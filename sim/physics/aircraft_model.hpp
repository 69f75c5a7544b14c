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

  /// Holds the airframe where it is (a launcher's hold-back: a fixed joint to the ground, so it
  /// stays put under idle thrust and its sensors read rest), or releases it. reset() releases.
  void set_held(bool held);
  bool held() const { return hold_ != nullptr; }

  /// Advances by dt_s with the given actuator commands (project convention) in air moving at
  /// `wind_ned` (m/s). Returns false once a load or the state has become non-finite (a fault:
  /// the model stops and keeps the last finite state; nothing non-finite reaches ODE's inputs).
  bool step(const fc::ActuatorCommands& cmd, const Eigen::Vector3d& wind_ned, double dt_s,
            std::uint64_t time_us);

  /// Largest error of TruthState::alpha_rad and beta_rad against the exact angles of the
  /// reported air velocity, rad (float arithmetic; aircraft_model_test checks it).
  static constexpr double kReportedAngleErrorRad = 1e-6;

  /// The state after the last step (the parts only readers need are formed here, once per step
  /// at most: the physics itself never uses them). Valid until the next step or reset.
  const TruthState& truth() const {
    if (truth_stale_) complete_truth();
    return truth_;
  }
  /// The CG's position, m, NED: as truth().pos_ned, without forming the rest of the truth.
  const Eigen::Vector3d& position_ned() const { return truth_.pos_ned; }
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
  /// Attaches the contact box to the body (at its offset) or detaches it (see collide).
  void attach_box(bool attach);
  /// NED vector -> FRD with the current attitude (R_nb^T v, as three column dot products).
  Eigen::Vector3d to_body(const Eigen::Vector3d& v_ned) const {
    return {r_nb_.col(0).dot(v_ned), r_nb_.col(1).dot(v_ned), r_nb_.col(2).dot(v_ned)};
  }
  /// Reads ODE's state into the parts of the truth the physics uses (position, velocity, attitude
  /// matrix, body rates, density, contact); the rest waits for complete_truth.
  void update_truth(const Eigen::Vector3d& wind_ned, double dt_s, std::uint64_t time_us);
  /// The readers' parts of the truth (attitude quaternion, specific force, air data, thrust).
  void complete_truth() const;

  /// One surface's per-step constants, formed once from its SurfaceDef (body axes, FRD). The cp's
  /// velocity along an axis a is (v + w x cp) . a = v . a + w . (cp x a), and a force f along a at
  /// the cp has the moment cp x (f a) = f (cp x a): the two cross products serve both.
  struct SurfaceTerms {
    Eigen::Vector3d forward = Eigen::Vector3d::Zero();
    Eigen::Vector3d up = Eigen::Vector3d::Zero();
    Eigen::Vector3d span = Eigen::Vector3d::Zero();          ///< forward x up
    Eigen::Vector3d cp_x_forward = Eigen::Vector3d::Zero();  ///< m
    Eigen::Vector3d cp_x_up = Eigen::Vector3d::Zero();       ///< m
    std::size_t servo = 0;   ///< which servo moves the flap (any, with flap_sign 0, if none)
    double flap_sign = 0.0;  ///< deflection = sign * servo angle; 0: no flap
  };
  static void near_callback(void* data, dGeomID a, dGeomID b);

  Airframe airframe_;
  double home_alt_msl_m_;
  /// ODE's own self-threaded implementation, given to the world explicitly (see the constructor).
  dThreadingImplementationID threading_ = nullptr;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dJointID hold_ = nullptr;  ///< the launcher's fixed joint while held
  dBodyID body_ = nullptr;
  dGeomID ground_ = nullptr;
  dGeomID box_ = nullptr;
  /// Where ODE keeps the body's state (its getters return pointers into the body, valid while it
  /// exists): read through these each step instead of five library calls.
  struct OdeState {
    const dReal* pos = nullptr;    ///< NWU, m
    const dReal* quat = nullptr;   ///< FLU -> NWU, w x y z
    const dReal* rot = nullptr;    ///< FLU -> NWU, 3x4 row-major
    const dReal* vel = nullptr;    ///< NWU, m/s
    const dReal* rates = nullptr;  ///< world axes (NWU), rad/s
  } ode_;
  std::array<Servo, fc::kActuatorCount> servos_{};
  Propeller propeller_;
  Eigen::Vector3d external_force_frd_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d prev_vel_ned_ = Eigen::Vector3d::Zero();
  /// Formed by update_truth (the physics' part) and complete_truth (the rest, on first read).
  mutable TruthState truth_;
  mutable bool truth_stale_ = false;
  double truth_dt_s_ = 0.0;                         ///< the last step's dt, for the specific force
  std::array<dReal, 4> q_ode_{1.0, 0.0, 0.0, 0.0};  ///< ODE's body quaternion after the last step
  /// truth_'s attitude as a rotation FRD->NED.
  Eigen::Matrix3d r_nb_ = Eigen::Matrix3d::Identity();
  /// check_airframe bounds the count.
  std::array<SurfaceTerms, AirframeLimits::kMaxSurfaces> surfaces_{};
  /// The propeller's position x axis, m: the moment arm of its thrust, and the axial flow term.
  Eigen::Vector3d prop_arm_ = Eigen::Vector3d::Zero();
  double density_alt_m_ = -1e9;
  double contact_radius_m_ = 1.0;
  bool box_attached_ = false;
  int contact_count_ = 0;
  bool airborne_ = false;
  GroundEvent ground_event_ = GroundEvent::None;
  GroundContact ground_contact_;
  bool faulted_ = false;
  std::uint32_t nonfinite_loads_ = 0;
  std::uint32_t nonfinite_states_ = 0;
};

}  // namespace sim
