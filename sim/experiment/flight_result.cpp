// SPDX-License-Identifier: MIT
#include "sim/experiment/flight_result.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "shared/failure/failure_component.hpp"
#include "sim/experiment/json_field.hpp"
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
  for (const TimelineEvent& e : r.timeline)
    timeline.push_back({e.t_s, e.state, e.mask, e.components});
  nlohmann::json j{{"id", r.id},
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
  if (!r.detections.empty()) {
    nlohmann::json d = nlohmann::json::array();
    for (const SensorDetection& e : r.detections)
      d.push_back({e.fault, num_or_null(e.onset_s), num_or_null(e.detected_s)});
    j["detections"] = d;
  }
  // Only for a flight of a table file: other results keep their bytes.
  if (!r.failure_table_fnv1a64.empty()) j["failure_table_fnv1a64"] = r.failure_table_fnv1a64;
  return j;
}

FlightResult result_from_json(const nlohmann::json& j) {
  constexpr std::string_view kRecord = "result";
  FlightResult r;
  read_field(j, kRecord, "id", r.id);
  read_field(j, kRecord, "controller", r.controller);
  read_field(j, kRecord, "condition", r.condition);
  read_field(j, kRecord, "seed", r.seed);
  read_field(j, kRecord, "failure_seed", r.failure_seed);
  if (j.contains("failure_table_fnv1a64"))  // results written before tables flew have none
    read_field(j, kRecord, "failure_table_fnv1a64", r.failure_table_fnv1a64);
  std::string outcome;
  read_field(j, kRecord, "outcome", outcome);
  r.outcome = outcome_from(outcome);
  read_field(j, kRecord, "end_reason", r.end_reason);
  read_field(j, kRecord, "duration_s", r.duration_s);
  read_number_or_null(j, kRecord, "crash_time_s", r.crash_time_s);
  read_field(j, kRecord, "crash_state", r.crash_state);
  read_field(j, kRecord, "crash_mask", r.crash_mask);
  read_field(j, kRecord, "distance_m", r.distance_m);
  read_field(j, kRecord, "mission_finished", r.mission_finished);
  read_field(j, kRecord, "mission_index", r.mission_index);
  read_field(j, kRecord, "track_points", r.track_points);
  read_number_or_null(j, kRecord, "dtw_m", r.dtw_m);
  read_number_or_null(j, kRecord, "dtw_norm_m", r.dtw_norm_m);
  read_field(j, kRecord, "dtw_path_length", r.dtw_path_length);
  read_number_or_null(j, kRecord, "rms_xtrack_m", r.rms_xtrack_m);
  read_number_or_null(j, kRecord, "max_xtrack_m", r.max_xtrack_m);
  read_number_or_null(j, kRecord, "off_track_fraction", r.off_track_fraction);
  read_number_or_null(j, kRecord, "onset_deviation_m", r.onset_deviation_m);
  read_field(j, kRecord, "onsets", r.onsets);
  // Each event is [t_s, state, mask, components]; a result written before the components were
  // recorded has [t_s, state, mask], whose failed components are the actuators of its mask.
  if (!j.is_object() || !j.contains("timeline"))
    throw std::invalid_argument("result: field 'timeline' missing");
  const nlohmann::json& timeline = j.at("timeline");
  const auto bad_timeline = [] {
    return std::invalid_argument("result: field 'timeline' has the wrong type");
  };
  if (!timeline.is_array()) throw bad_timeline();
  for (const nlohmann::json& e : timeline) {
    if (!e.is_array() || (e.size() != 3 && e.size() != 4)) throw bad_timeline();
    try {
      TimelineEvent ev{e[0].get<double>(), e[1].get<std::uint8_t>(), e[2].get<std::uint8_t>()};
      ev.components = e.size() == 4 ? e[3].get<std::uint16_t>() : ev.mask;
      r.timeline.push_back(ev);
    } catch (const nlohmann::json::exception&) {
      throw bad_timeline();
    }
    if (const TimelineEvent& ev = r.timeline.back(); (ev.components & ~fc::kAllComponents) != 0)
      throw std::invalid_argument(
          fmt::format("result: field 'timeline': the event at {} s has components 0x{:x}, beyond "
                      "the {} components of the chain",
                      ev.t_s, ev.components, fc::kComponentCount));
  }
  // Optional (only flights with sensor faults have it); null = never.
  if (const auto d = j.find("detections"); d != j.end()) {
    if (!d->is_array())
      throw std::invalid_argument("flight result: \"detections\" is not an array");
    const auto num = [](const nlohmann::json& v) {
      return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
    };
    for (const nlohmann::json& e : *d) {
      if (!e.is_array() || e.size() != 3 || !e[0].is_string())
        throw std::invalid_argument(
            "flight result: a \"detections\" entry is not [fault, onset, detected]");
      r.detections.push_back({e[0].get<std::string>(), num(e[1]), num(e[2])});
    }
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
