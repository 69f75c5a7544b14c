// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "firmware/app/app_config.hpp"
#include "firmware/app/flight_status.hpp"
#include "firmware/app/perf_counter.hpp"
#include "firmware/app/task_budget.hpp"
#include "hal/rc_input.hpp"
#include "shared/control/attitude_controller.hpp"
#include "shared/control/mixer.hpp"
#include "shared/control/position_controller.hpp"
#include "shared/core/actuator.hpp"
#include "shared/core/mission_item.hpp"
#include "shared/core/vehicle_state.hpp"
#include "shared/failure/failure_system.hpp"
#include "shared/rcac/rcac_attitude_augmentation.hpp"

namespace fw {

/// The flight application: one task graph, the same on every board and in SITL.
///   state -> position control (L1 + TECS + mission, 50 Hz) -> attitude control (angle P -> rate
///   PI + FF, each optionally augmented by RCAC, 250 Hz) -> mixer -> failure injector -> outputs
///   (with FW_AF_INJECT = 1 the injector acts on the control channels just before the mixer).
/// The caller owns I/O and time: it calls tick() once per base tick (fc::kBaseTickUs) with the
/// latest state and RC frame, and sends the returned commands to the outputs.
/// Statically allocatable: no heap, nothing torn down.
class FlightApp {
 public:
  explicit FlightApp(const AppConfig& config);
  FlightApp(const FlightApp&) = delete;
  FlightApp& operator=(const FlightApp&) = delete;

  /// Validates and starts a mission (the span must outlive the app). Nothing flies from a bad one.
  fc::MissionCheck load_mission(std::span<const fc::MissionItem> mission);

  /// One base tick. Returns the actuator commands after the failure injector.
  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                            const hal::RcFrame& rc);

  const FlightStatus& status() const { return status_; }
  /// L1 / TECS / mission internals after the last position-control tick, built on request (the
  /// struct is large: the 50 Hz tick does not pay for it).
  fc::PositionControlStatus position_status() const { return position_.status(); }

  /// Counts each task's cost with the board's counter (DWT cycles, QEMU instructions); off by
  /// default.
  void set_cost_reader(CostReader read) { cost_ = read; }
  const PerfCounter& perf(Task t) const { return perf_[static_cast<std::size_t>(t)]; }
  const AppConfig& config() const { return config_; }
  const fc::FailureSystem& failure() const { return failure_; }
  /// One RCAC channel's record of the last tick (z, u, rho, trace P, counters), built on request:
  /// the loggers read it at their own rate, the 250 Hz tick does not pay for it.
  fc::RcacLogRecord rcac_log(fc::RcacAxis axis) const { return rcac_.log(axis); }
  /// Replays a recorded failure timeline instead of sampling (storage owned by the caller).
  fc::TimelineError set_failure_replay(std::span<const fc::FailureTimelineEntry> timeline) {
    return failure_.set_replay(timeline);
  }

 private:
  void run_attitude(const fc::VehicleState& state, const fc::AttitudeSolution& att, float dt_s);
  PerfCounter& counter(Task t) { return perf_[static_cast<std::size_t>(t)]; }

  AppConfig config_;
  fc::PositionController position_;
  fc::AttitudeController attitude_;
  fc::RcacAttitudeAugmentation rcac_;
  fc::Mixer mixer_;
  fc::FailureSystem failure_;
  FlightStatus status_{};
  std::array<PerfCounter, kTaskCount> perf_{};
  CostReader cost_ = nullptr;
  std::uint64_t last_tick_us_ = 0;
  std::uint64_t last_position_us_ = 0;
  bool started_ = false;
};

}  // namespace fw
