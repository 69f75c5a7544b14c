// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <variant>

#include "firmware/app/flight_status.hpp"
#include "firmware/app/sensor_input.hpp"
#include "firmware/budget/fine_timer.hpp"
#include "firmware/perf/perf_counter.hpp"
#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_system.hpp"

namespace fw {

/// FailureBench's batch copies (the replay) and, in the same memory, its joint system (after it).
struct FailureBenchCopies {
  std::array<fc::FailureSystem, 4> systems{};  // each holds its ~10 KB table: 4 fit the RAM
};
struct FailureBenchJoint {
  fc::FailureSystem system{};
  fc::JointFailureStorage storage{};
  SensorInput samples{};  ///< the drivers' buffer of a tick, attacked in place
};

/// The failure chain's decision and the injector timed in batches, finer than the counter's
/// 40-instruction step. kCopies failure systems, configured as the application's, get the
/// application's inputs of every tick (RC channels; the channel demand and the mixer's commands it
/// had): fed alike they stay in the application's state, so each call does the application's
/// work. One reading spans the kCopies calls of a batch; a call's cost is the batch's divided by
/// kCopies, rounded up, so the step becomes 40 / kCopies and the counter's own cost is spread over
/// the batch (the loop's few instructions per call stay in: conservative). Every tick the copies'
/// masks and outputs are compared with the application's: a mismatch means the copies no longer
/// measure the application's work.
class FailureBench {
 public:
  static constexpr std::uint32_t kCopies = 4;
  static_assert(std::tuple_size_v<decltype(FailureBenchCopies::systems)> == kCopies);

  explicit FailureBench(const fc::FailureConfig& config);

  /// After FlightApp::tick. `attitude_ran`: the state was finite, so the mixer (and the channel
  /// injection point) ran this tick.
  void on_tick(std::uint64_t now_us, std::span<const std::uint16_t> rc_pulse_us,
               const FlightStatus& status, bool attitude_ran, CostReader read);

  /// The joint profile, after the replay (the batch copies' memory then holds one joint
  /// system): the joint chain (`sensors`, FW_AF_SNS_EN's rules and effects) decides on every
  /// 250 Hz tick of `ticks` with the switch on, and the sensor injection point of the
  /// application attacks `sample` in place (copied into the drivers' buffer before each tick,
  /// untimed, as a driver writes it), each call timed alone with the FineTimer. False when the
  /// joint configuration is refused.
  bool run_joint(const fc::SensorFailureConfig& sensors, const SensorInput& sample,
                 std::uint64_t start_us, std::uint32_t ticks);

  const PerfCounter& decide() const { return decide_; }
  const PerfCounter& inject() const { return inject_; }
  const PerfCounter& joint_decide() const { return joint_decide_; }
  const PerfCounter& sensor_inject() const { return sensor_inject_; }
  const FineTimer& fine_timer() const { return fine_; }
  /// Sensor onsets and the most sensors failed at once in the joint profile.
  std::uint32_t joint_sensor_onsets() const { return joint_sensor_onsets_; }
  std::uint32_t joint_max_sensors() const { return joint_max_sensors_; }
  std::uint32_t mismatches() const { return mismatches_; }
  /// The tick (its time, us) of each batch's first worst reading.
  std::uint64_t worst_decide_us() const { return worst_decide_us_; }
  std::uint64_t worst_inject_us() const { return worst_inject_us_; }

 private:
  fc::FailureConfig config_{};
  std::variant<FailureBenchCopies, FailureBenchJoint> rig_{};
  PerfCounter decide_{};
  PerfCounter inject_{};
  PerfCounter joint_decide_{};
  PerfCounter sensor_inject_{};
  FineTimer fine_{};
  std::uint32_t joint_sensor_onsets_ = 0;
  std::uint32_t joint_max_sensors_ = 0;
  std::uint32_t mismatches_ = 0;
  std::uint64_t worst_decide_us_ = 0;
  std::uint64_t worst_inject_us_ = 0;
};

}  // namespace fw
