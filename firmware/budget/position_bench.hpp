// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "firmware/app/flight_app.hpp"
#include "firmware/budget/fine_timer.hpp"
#include "firmware/perf/perf_counter.hpp"
#include "shared/control/position_controller.hpp"

namespace fw {

/// The position control per 50 Hz update to within a few instructions. The application's own
/// counter reads each of the update's three parts (navigator, L1, TECS; three ticks) with the
/// 40-instruction timer, so its worst per update can read up to three counter steps high. Here
/// each part the application ran is run again on a byte copy of its controller taken before the
/// tick, with the same dt and the state the budget image rebuilds (the application's while no
/// sensor check fired, which the image requires), timed by the FineTimer (within 6 instructions a
/// part); the copy must then equal the application's controller byte for byte, i.e. the same
/// path was timed. An update that is not reproduced so counts with the application's own reading,
/// and the image fails (it also fails when the bench counts other updates than the application,
/// e.g. an L1 part twice without TECS). The parts alone are timed: the application's glue around
/// them (its counter reads, dt and flags, the setpoint copies, the recovery step of the
/// auto-recovery modes, some 50 instructions an update) is not.
class PositionBench {
 public:
  PositionBench() { timer_.calibrate(64); }

  /// Before FlightApp::tick: the controller as the tick finds it.
  void before_tick(const FlightApp& app);
  /// After it, on the state it flew on.
  void after_tick(const FlightApp& app, const fc::VehicleState& state, std::uint64_t now_us);

  /// One entry per update (the three parts together).
  const PerfCounter& per_update() const { return per_update_; }
  /// Updates not reproduced (counted with the application's reading).
  std::uint32_t mismatches() const { return mismatches_; }
  /// The tick (its time, us) of the worst update's last part.
  std::uint64_t worst_at_us() const { return worst_at_us_; }

 private:
  void close_update(std::uint32_t coarse, std::uint64_t now_us);

  FineTimer timer_{};
  fc::PositionController copy_{};
  std::array<std::uint32_t, kPositionPartCount> part_counts_{};
  bool started_ = false;
  std::uint64_t last_navigator_us_ = 0;
  std::uint64_t last_position_us_ = 0;
  std::uint64_t coarse_sum_ = 0;  ///< the application's Task::Position sum before the tick
  std::uint32_t update_cost_ = 0;
  bool update_ok_ = true;
  bool update_open_ = false;
  PerfCounter per_update_{};
  std::uint32_t mismatches_ = 0;
  std::uint64_t worst_at_us_ = 0;
};

}  // namespace fw
