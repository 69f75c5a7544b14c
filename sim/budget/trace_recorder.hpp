// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "firmware/perf/budget_trace.hpp"
#include "shared/core/mission_item.hpp"
#include "shared/params/param_store.hpp"
#include "sim/sitl/autopilot.hpp"

namespace sim::budget {

/// An Autopilot that passes every tick to `inner` and records its exact inputs, for the budget
/// image to replay in QEMU (firmware/perf/budget_trace.hpp). The trace carries the sensor
/// samples the application sees (so the replay runs the estimator): the flight must be flown on
/// the estimate (Scenario::state_source Estimate) with an inner autopilot that takes sensors.
class TraceRecorder final : public sitl::SensorAutopilot {
 public:
  explicit TraceRecorder(sitl::SensorAutopilot& inner) : inner_(inner) {}

  /// The state tick cannot be recorded: throws std::logic_error.
  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                            const hal::RcFrame& rc) override;
  /// Records the drivers' samples, then passes them to the inner autopilot (which may attack
  /// them in place).
  fc::ActuatorCommands tick(std::uint64_t now_us, fw::SensorInput& sensors,
                            const hal::RcFrame& rc) override;
  sitl::AutopilotStatus status() const override { return inner_.status(); }

  std::size_t record_count() const { return records_.size() / fw::trace::kRecordBytes; }

  /// The whole trace: header, every parameter of `params` that differs from its default, the
  /// mission, the records. Throws std::invalid_argument naming what does not fit the format.
  std::vector<std::uint8_t> serialize(const fc::ParamStore& params,
                                      std::span<const fc::MissionItem> mission,
                                      std::uint64_t seed) const;

 private:
  sitl::SensorAutopilot& inner_;
  std::vector<std::uint8_t> records_;
};

/// Writes `bytes` to `path`; throws std::runtime_error naming the file on failure.
void write_file(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace sim::budget
