// SPDX-License-Identifier: MIT
#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/experiment/experiment_design.hpp"

namespace sim::experiment {

/// How a flight ended, for the statistics: only Completed flights have a DTW.
enum class FlightOutcome : std::uint8_t {
  Completed,  ///< mission finished, touchdown or duration elapsed, no crash
  Crash,      ///< hard ground contact: recorded with its time, counted, no DTW
  Fault,      ///< non-finite physics, or the worker process died / exited without a result
};
std::string_view to_string(FlightOutcome o);

/// A failure-chain transition as the report draws it.
struct TimelineEvent {
  double t_s = 0.0;        ///< sim time, s
  std::uint8_t state = 0;  ///< failure table index after the transition
  std::uint8_t mask = 0;   ///< failed actuators after (bit i = fc::Actuator i)
  /// Every failed component after: the actuators of `mask` in bits 0..4, with the joint chain
  /// the sensors in bits 5..10 (fc::ComponentMask, shared/failure/failure_component.hpp).
  std::uint16_t components = 0;
};

/// A sensor fault of one flight: when its sensor first failed (the joint chain) and when the
/// flight application's check first detected it (FlightStatus::sensor_faults); NaN = never. A
/// detection without an onset is a false alarm.
struct SensorDetection {
  /// "gps_dead_reckoning", "gps_lost", "airspeed", "baro_stuck", "gps_pos_rejected",
  /// "gps_pos_reset", "mag_rejected", "baro_drift", "gyro_stuck", "accel_stuck", "gyro_bias",
  /// "accel_bias"
  std::string fault;
  double onset_s = std::numeric_limits<double>::quiet_NaN();
  double detected_s = std::numeric_limits<double>::quiet_NaN();
  bool operator==(const SensorDetection&) const = default;
};

/// What one flight of the ensemble produced (flights/<id>.json; written last, atomically: its
/// presence marks the flight complete for resume and merge).
struct FlightResult {
  std::string id;
  std::string controller;  ///< configuration name (resolve_controllers)
  std::string condition;   ///< condition name
  std::uint64_t seed = 0;
  std::uint32_t failure_seed = 0;  ///< FW_AF_SEED used
  /// The condition's failure table file as flown (sim::failure_table_fnv1a64, 16 hex digits);
  /// empty when the flight flew FW_AF_TABLE's table.
  std::string failure_table_fnv1a64;
  FlightOutcome outcome = FlightOutcome::Completed;
  std::string end_reason;   ///< sim::sitl::to_string(FlightEnd) or the fault's cause
  double duration_s = 0.0;  ///< simulated, s
  double crash_time_s = std::numeric_limits<double>::quiet_NaN();  ///< sim time of the crash, s
  std::uint8_t crash_state = 0;  ///< failure table index at the crash (0 = no failure)
  std::uint8_t crash_mask = 0;   ///< failed actuators at the crash (bit i = fc::Actuator i)
  double distance_m = 0.0;       ///< flown over the ground, m
  bool mission_finished = false;
  std::uint64_t mission_index = 0;
  std::uint64_t track_points = 0;  ///< samples in the CSV track (and the DTW)
  double dtw_m = std::numeric_limits<double>::quiet_NaN();       ///< DTW sum vs the plan, m
  double dtw_norm_m = std::numeric_limits<double>::quiet_NaN();  ///< DTW / warping path length, m
  std::uint64_t dtw_path_length = 0;
  /// Cross-track metrics from the planned legs (track_metrics.hpp), over the whole flown track;
  /// NaN for a fault. The statistics use completed flights only.
  double rms_xtrack_m = std::numeric_limits<double>::quiet_NaN();
  double max_xtrack_m = std::numeric_limits<double>::quiet_NaN();
  double off_track_fraction = std::numeric_limits<double>::quiet_NaN();  ///< of samples > 20 m off
  double onset_deviation_m =
      std::numeric_limits<double>::quiet_NaN();  ///< mean peak in 10 s after onsets
  std::uint64_t onsets = 0;                      ///< failure onsets with a window of samples
  std::vector<TimelineEvent> timeline;           ///< failure transitions
  /// Sensor faults with an onset or a detection (none in an actuator-only flight).
  std::vector<SensorDetection> detections;
};

nlohmann::json to_json(const FlightResult& r);
/// Throws std::invalid_argument naming the field.
FlightResult result_from_json(const nlohmann::json& j);

/// Writes `text` to `path` through a temporary file in the same directory and rename(2), so a
/// reader (or a resumed run) sees either the old file or the whole new one. Throws
/// std::runtime_error naming the file.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

/// Reads flights/<id>.json; empty if missing or unreadable (then the flight is not complete).
std::optional<FlightResult> read_result(const std::filesystem::path& path);

}  // namespace sim::experiment
