// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "hal/host/scripted_rc_input.hpp"
#include "shared/control/mixer_config.hpp"

namespace sim::sitl {

enum class LaunchMode : std::uint8_t {
  Catapult,  ///< held on the ground until it fires, then pushed along body x (launch detection)
  InAir,     ///< placed in the air at a speed, trimmed
};

/// What the flight application flies on.
enum class StateSource : std::uint8_t {
  Truth,     ///< the simulator's true state (for comparison, and for autopilots without one)
  Estimate,  ///< the default: the application's onboard estimator on the sensor samples
};

/// The PWM stage of the default airframe: fc::mixer_config() of the parameter table's defaults
/// (PWM_AUX_*), as a board with default parameters drives its AUX outputs.
fc::PwmConfig default_servo_pwm();

/// Everything that makes one flight different from another, except the autopilot and the plan.
struct Scenario {
  std::uint64_t seed = 1;
  double duration_s = 300.0;             ///< end of the flight at the latest
  std::uint32_t physics_rate_hz = 1000;  ///< dWorldStep rate
  std::uint32_t control_divider = 4;     ///< control ticks every N physics steps (250 Hz)
  bool stop_when_mission_finished = true;

  Eigen::Vector3d wind_ned = Eigen::Vector3d::Zero();  ///< steady wind (air velocity), m/s
  double turbulence_w20_m_s = 0.0;                     ///< Dryden W20; 0 = none
  bool sensor_noise = true;
  /// Estimate (the default, as on a board): the estimator aligns on the ground, so it needs
  /// LaunchMode::Catapult, and the autopilot must estimate (a SensorAutopilot); the runner
  /// refuses a scenario without them by name. Truth: for comparison, an in-air start, and
  /// autopilots without an estimator.
  StateSource state_source = StateSource::Estimate;
  double home_alt_msl_m = 0.0;

  /// Failure switch on inside these [on, off) windows of sim time, on this 1-based RC channel (the
  /// flight application's FW_AF_RC_CHAN).
  std::vector<hal::host::ScriptedRcInput::Window> failure_switch;
  std::size_t failure_switch_channel = hal::host::ScriptedRcInput::kDefaultSwitchChannel;

  /// The servos' input. Set (the default: the default parameters' stage): the board's PWM stage
  /// with this configuration (fc::PwmMapper: trims, reversals, AUX assignment, disarmed pulses
  /// while the outputs are safe), its AUX pulses read back by the servo rail
  /// (hal::host::ActuatorSink: AUX1..5 = AIL_L, AIL_R, ELE, THR, RUD, 1000..2000 us), as the
  /// airframe's servos would; a flight application with other PWM_AUX_* parameters sets its own
  /// (FlightApp::config().pwm). Unset: the autopilot's commands straight to the servos,
  /// unquantised (an explicit opt-out, for tests of the commands themselves).
  std::optional<fc::PwmConfig> servo_pwm = default_servo_pwm();

  LaunchMode launch = LaunchMode::Catapult;
  double launch_time_s = 1.0;         ///< catapult fires (and releases the airframe) at this time
  double catapult_accel_m_s2 = 40.0;  ///< along body x
  double catapult_duration_s = 0.35;
  double launch_pitch_rad = 0.0;    ///< attitude on the ground / in the air
  double launch_heading_rad = 0.0;  ///< 0 = north
  double in_air_alt_m = 50.0;
  double in_air_speed_m_s = 15.0;
  double in_air_throttle = 0.3;

  std::uint32_t log_divider = 5;  ///< one CSV row every N control ticks (50 Hz)
};

}  // namespace sim::sitl
