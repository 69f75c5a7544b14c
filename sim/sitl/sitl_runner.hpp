// SPDX-License-Identifier: MIT
#pragma once
// The in-process lock-step SITL runner: the simulator owns an integer microsecond clock, steps
// the physics at Scenario::physics_rate_hz, and ticks the flight application every
// Scenario::control_divider physics steps with the sensor samples (or, with Scenario::state_source
// Truth, the true vehicle state) and the scripted RC frame.
// No threads and no wall clock: the same scenario and seed give the same flight.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "hal/host/actuator_sink.hpp"
#include "hal/host/scripted_rc_input.hpp"
#include "hal/host/sim_clock.hpp"
#include "shared/control/pwm_mapper.hpp"
#include "shared/core/mission_item.hpp"
#include "shared/core/vehicle_state.hpp"
#include "sim/physics/aircraft_model.hpp"
#include "sim/physics/airframe.hpp"
#include "sim/physics/sensor_suite.hpp"
#include "sim/physics/wind_field.hpp"
#include "sim/sitl/autopilot.hpp"
#include "sim/sitl/csv_log_writer.hpp"
#include "sim/sitl/flight_summary.hpp"
#include "sim/sitl/scenario.hpp"

namespace sim::sitl {

/// The sensor suite's configuration a scenario flies with.
SensorSuite::Config sensor_config(const Scenario& s);

/// The true state as the flight application's input (float, FRD/NED).
fc::VehicleState to_vehicle_state(const TruthState& t, bool landed);

class SitlRunner {
 public:
  /// `autopilot` and `log` (optional) must outlive the runner. Throws std::invalid_argument naming
  /// the scenario field for a bad scenario (zero rates, a divider that does not divide 1 s, an
  /// estimate for an autopilot that is no SensorAutopilot or without a ground alignment, ...).
  SitlRunner(const Scenario& scenario, const Airframe& airframe, Autopilot& autopilot,
             std::span<const fc::MissionItem> mission, CsvLogWriter* log = nullptr);

  /// Runs until the duration, the mission's end, a crash or a fault.
  FlightSummary run();
  /// One control period: RC, sensors, autopilot tick, then control_divider physics steps.
  /// Returns false when the flight has ended (see summary().end).
  bool step();

  std::uint64_t now_us() const { return clock_.now_us(); }
  const TruthState& truth() const { return model_.truth(); }
  const SensorSample& sensors() const { return sensors_.sample(); }
  const fc::ActuatorCommands& commands() const { return sink_.latched(); }
  const FlightSummary& summary() const { return summary_; }
  AircraftModel& model() { return model_; }
  bool ended() const { return ended_; }

 private:
  void end(FlightEnd why);
  void track_cross_track(const AutopilotStatus& st);

  Scenario sc_;
  Autopilot& autopilot_;
  SensorAutopilot* sensor_autopilot_;  ///< the same autopilot when it estimates, else null
  std::vector<fc::MissionItem> mission_;
  CsvLogWriter* log_;
  AircraftModel model_;
  WindField wind_;
  SensorSuite sensors_;
  hal::host::SimClock clock_;
  hal::host::ScriptedRcInput rc_;
  hal::host::ActuatorSink sink_;
  std::optional<fc::PwmMapper> pwm_;  ///< Scenario::servo_pwm
  std::uint64_t physics_dt_us_ = 1000;
  std::uint64_t end_us_ = 0;
  std::uint64_t catapult_on_us_ = 0;
  std::uint64_t catapult_off_us_ = 0;
  std::size_t first_waypoint_ = 0;
  Eigen::Vector3d last_pos_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d launch_ne_ = Eigen::Vector2d::Zero();
  /// The leg being flown, for the cross-track: to item leg_to_ (mission_.size() before the
  /// first) from flown_[0], the points flown before it, newest first (the launch point, then the
  /// items flown).
  std::size_t leg_to_ = static_cast<std::size_t>(-1);
  std::array<Eigen::Vector2d, 3> flown_{};
  std::size_t flown_count_ = 0;
  FlightSummary summary_;
  bool ended_ = false;
};

}  // namespace sim::sitl
