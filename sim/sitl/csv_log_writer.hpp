// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "shared/core/actuator.hpp"
#include "sim/io/output_file.hpp"
#include "sim/physics/sensor_suite.hpp"
#include "sim/physics/truth_state.hpp"

namespace sim::sitl {

/// One row of the flight log: truth, commands, servo states, sensors, failure switch and mask.
struct LogRow {
  const TruthState* truth = nullptr;
  const SensorSample* sensors = nullptr;
  fc::ActuatorCommands commands{};
  std::array<double, fc::kActuatorCount> actuator_state{};  ///< servo rad; THR: rotor speed / max
  bool failure_switch = false;
  std::uint8_t failure_mask = 0;
  std::size_t mission_index = 0;
};

/// Writes the CSV log (fixed column set and formatting, so one seed gives byte-identical files).
/// Every write is checked: a failed one throws sim::io::OutputError (a std::runtime_error) naming
/// the file; close() reports the last bytes.
class CsvLogWriter {
 public:
  /// Opens `path` for writing; throws sim::io::OutputError naming the file if it cannot.
  explicit CsvLogWriter(const std::filesystem::path& path);

  void write(const LogRow& row);
  /// Flushes and closes; throws sim::io::OutputError if the file did not get every byte.
  void close() { file_.close(); }
  std::uint64_t rows() const { return rows_; }

 private:
  io::OutputFile file_;
  std::uint64_t rows_ = 0;
};

}  // namespace sim::sitl
