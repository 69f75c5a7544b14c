// SPDX-License-Identifier: MIT
#include "sim/experiment/flight_result.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "sim/io/json_input.hpp"
#include "sim/io/output_file.hpp"

namespace sim::experiment {

std::string_view to_string(FlightOutcome o) {
  switch (o) {
    case FlightOutcome::Completed:
      return "completed";
    case FlightOutcome::Crash:
      return "crash";
    case FlightOutcome::Fault:
      return "fault";
  }
  return "?";
}

namespace {
// JSON has no NaN: "no value" is null.
nlohmann::json num_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}
double num_from(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}
FlightOutcome outcome_from(const std::string& s) {
  for (const FlightOutcome o :
       {FlightOutcome::Completed, FlightOutcome::Crash, FlightOutcome::Fault}) {
    if (to_string(o) == s) return o;
  }
  throw std::invalid_argument("result: field 'outcome' is '" + s + "' (completed, crash or fault)");
}
}  // namespace

nlohmann::json to_json(const FlightResult& r) {
  nlohmann::json timeline = nlohmann::json::array();
  for (const TimelineEvent& e : r.timeline) timeline.push_back({e.t_s, e.state, e.mask});
  return nlohmann::json{{"id", r.id},
                        {"controller", r.controller},
                        {"condition", r.condition},
                        {"seed", r.seed},
                        {"failure_seed", r.failure_seed},
                        {"outcome", to_string(r.outcome)},
                        {"end_reason", r.end_reason},
                        {"duration_s", r.duration_s},
                        {"crash_time_s", num_or_null(r.crash_time_s)},
                        {"crash_state", r.crash_state},
                        {"crash_mask", r.crash_mask},
                        {"distance_m", r.distance_m},
                        {"mission_finished", r.mission_finished},
                        {"mission_index", r.mission_index},
                        {"track_points", r.track_points},
                        {"dtw_m", num_or_null(r.dtw_m)},
                        {"dtw_norm_m", num_or_null(r.dtw_norm_m)},
                        {"dtw_path_length", r.dtw_path_length},
                        {"rms_xtrack_m", num_or_null(r.rms_xtrack_m)},
                        {"max_xtrack_m", num_or_null(r.max_xtrack_m)},
                        {"off_track_fraction", num_or_null(r.off_track_fraction)},
                        {"onset_deviation_m", num_or_null(r.onset_deviation_m)},
                        {"onsets", r.onsets},
                        {"timeline", timeline}};
}

FlightResult result_from_json(const nlohmann::json& j) {
  FlightResult r;
  const char* field = "";
  try {
    field = "id";
    r.id = j.at(field).get<std::string>();
    field = "controller";
    r.controller = j.at(field).get<std::string>();
    field = "condition";
    r.condition = j.at(field).get<std::string>();
    field = "seed";
    r.seed = j.at(field).get<std::uint64_t>();
    field = "failure_seed";
    r.failure_seed = j.at(field).get<std::uint32_t>();
    field = "outcome";
    r.outcome = outcome_from(j.at(field).get<std::string>());
    field = "end_reason";
    r.end_reason = j.at(field).get<std::string>();
    field = "duration_s";
    r.duration_s = j.at(field).get<double>();
    field = "crash_time_s";
    r.crash_time_s = num_from(j.at(field));
    field = "crash_state";
    r.crash_state = j.at(field).get<std::uint8_t>();
    field = "crash_mask";
    r.crash_mask = j.at(field).get<std::uint8_t>();
    field = "distance_m";
    r.distance_m = j.at(field).get<double>();
    field = "mission_finished";
    r.mission_finished = j.at(field).get<bool>();
    field = "mission_index";
    r.mission_index = j.at(field).get<std::uint64_t>();
    field = "track_points";
    r.track_points = j.at(field).get<std::uint64_t>();
    field = "dtw_m";
    r.dtw_m = num_from(j.at(field));
    field = "dtw_norm_m";
    r.dtw_norm_m = num_from(j.at(field));
    field = "dtw_path_length";
    r.dtw_path_length = j.at(field).get<std::uint64_t>();
    field = "rms_xtrack_m";
    r.rms_xtrack_m = num_from(j.at(field));
    field = "max_xtrack_m";
    r.max_xtrack_m = num_from(j.at(field));
    field = "off_track_fraction";
    r.off_track_fraction = num_from(j.at(field));
    field = "onset_deviation_m";
    r.onset_deviation_m = num_from(j.at(field));
    field = "onsets";
    r.onsets = j.at(field).get<std::uint64_t>();
    field = "timeline";
    for (const auto& e : j.at(field)) {
      r.timeline.push_back(
          {e.at(0).get<double>(), e.at(1).get<std::uint8_t>(), e.at(2).get<std::uint8_t>()});
    }
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(
        fmt::format("result: field '{}' missing or of the wrong type", field));
  }
  return r;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  io::write_file_atomically(path, text);  // every write and the close checked; sim::io::OutputError
}

std::optional<FlightResult> read_result(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    return result_from_json(io::load_json_file(path));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace sim::experiment
