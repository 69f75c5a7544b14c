// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "firmware/app/sensor_monitors.hpp"
#include "shared/control/position_controller.hpp"
#include "shared/core/actuator.hpp"
#include "shared/core/control_demand.hpp"
#include "shared/failsafe/auto_recovery.hpp"
#include "shared/failsafe/failsafe_types.hpp"
#include "shared/failure/failure_component.hpp"
#include "shared/failure/failure_event.hpp"

namespace fw {

/// Which part of the configuration FlightApp refused at construction (FlightApp::config_check()
/// says why). The refused module does not fall back silently to what it had: the failure system is
/// then off (no failure is injected from a configuration nobody asked for), RCAC keeps its
/// defaults (off: the PX4 laws alone).
enum class ConfigFault : std::uint8_t { None, FailureTable, Rcac, Estimator };

/// The onboard estimator's preflight check (PX4 v1.10 commander's EKF arming check, on a sensor
/// input): the application flies nothing (safe outputs, no launch detection) until it has passed
/// once, as PX4 refuses to arm; a later fault is reported, not acted on (PX4 does not disarm in
/// the air).
enum class EstimatorCheck : std::uint8_t {
  NotRun,          ///< state input: there is no onboard estimate
  NotAligned,      ///< attitude, heading or position not yet initialised (EkfOutput::valid)
  FilterFault,     ///< estimator_status.filter_fault_flags non-zero ("EKF internal checks")
  InnovationTest,  ///< a test ratio above its COM_ARM_EKF_* limit (vel, pos, hgt, yaw)
  Passed,
};

/// Sensor input: the IMU voters (fw::ImuSelection), as PX4 v1.10's sensor_selection and its
/// failover report; built on request (FlightApp::imu_vote()) from the voters, which hold it.
struct ImuVote {
  std::uint8_t gyro = 0;          ///< the selected gyro's IMU (0: the primary)
  std::uint8_t accel = 0;         ///< the selected accelerometer's IMU
  std::uint32_t failovers = 0;    ///< gyro and accelerometer failovers together
  std::uint64_t failover_us = 0;  ///< the last failover's time (0: none)
  std::uint32_t bias_resets = 0;  ///< the estimator's IMU bias resets on a new selection
  bool all_failed = false;        ///< no healthy gyro or no healthy accelerometer left
};

/// What one tick of the flight application decided, for logs and telemetry.
struct FlightStatus {
  std::uint64_t tick = 0;                   ///< base ticks since start
  std::uint64_t time_us = 0;                ///< time of the tick
  fc::PositionControlOutput attitude_sp{};  ///< from position control (50 Hz, held between)
  Eigen::Vector3f euler_rate_sp = Eigen::Vector3f::Zero();  ///< rad/s, incl. RCAC angle terms
  Eigen::Vector3f body_rate_sp = Eigen::Vector3f::Zero();   ///< rad/s FRD, after limits
  fc::ControlDemand pid{};                                  ///< rate-loop PID outputs
  fc::ControlDemand demand{};        ///< after RCAC mixing and trims: the mixer input
  fc::ActuatorCommands commanded{};  ///< mixer output (before the failure injector)
  fc::ActuatorCommands output{};     ///< after the injector: what the actuators get
  std::uint8_t failure_state = 0;    ///< index into the failure table (0 = ground)
  std::uint8_t failure_mask = 0;     ///< bit i = actuator i failed
  /// Every failed component: the actuators (failure_mask), then GPS, ARSP, BARO, MAG, GYRO, ACC in
  /// bits 5..10 with the joint chain (fc::component_name)
  fc::ComponentMask failure_components = 0;
  bool failure_switch = false;                      ///< RC switch as seen this tick
  std::optional<fc::FailureEvent> failure_event{};  ///< a transition happened this tick
  bool rcac_active = false;  ///< RCAC adapting this tick (per-channel records: FlightApp::rcac_log)
  std::uint32_t nonfinite_state_count = 0;            ///< ticks whose state input was rejected
  ConfigFault config_fault = ConfigFault::None;       ///< a refused configuration, every tick
  fc::NavState nav_state = fc::NavState::Mission;     ///< what flies: the mode or the failsafe's
  std::uint8_t failsafe_causes = 0;                   ///< fc::failsafe_cause bits in force
  std::optional<fc::FailsafeEvent> failsafe_event{};  ///< an entry or exit happened this tick
  /// Sensor input: this tick's estimator check, and whether it has passed once (the application
  /// is "armed": it flies). The estimator's whole status: FlightApp::estimator().status().
  EstimatorCheck estimator_check = EstimatorCheck::NotRun;
  bool estimator_armed = false;
  std::uint16_t estimator_filter_faults = 0;  ///< estimator_status.filter_fault_flags
  std::uint32_t estimator_resets = 0;         ///< the estimator re-initialised from the sensors
  /// Sensor input: when each sensor fault was detected (0 = not), and so responded to.
  SensorFaults sensor_faults{};
  /// The GPS-failure glide's termination request, NAV_GPSF_LT after the glide started (0: none;
  /// the first one): logged and ignored, as PX4 v1.10 with CBRK_FLIGHTTERM at its default.
  std::uint64_t gps_failure_termination_us = 0;
  /// NAV_*_ACT 4: the auto-recovery's stage (comms hold, airfield home, ...), none otherwise
  fc::RecoveryStage recovery_stage = fc::RecoveryStage::None;
  /// The geofence at its last check (every 200 ms while GF_ACTION is not 0, as PX4 v1.10's
  /// navigator), and the breaches counted since start (each entry into violation).
  bool geofence_violated = false;
  std::uint32_t geofence_breaches = 0;
  std::uint64_t geofence_breach_us = 0;  ///< time of the last breach's start (0: none)
};

}  // namespace fw
