// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_summary.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "sim/dtw/track_comparison.hpp"
#include "sim/experiment/ensemble_runner.hpp"

namespace sim::experiment {

std::vector<Point2> read_track(const std::filesystem::path& csv) {
  std::ifstream f(csv);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open", csv.string()));
  std::vector<Point2> out;
  std::string line;
  std::size_t n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (n == 1) continue;  // header
    const char* p = line.c_str();
    char* end = nullptr;
    std::strtod(p, &end);  // t_s
    if (end == p || *end != ',') throw std::runtime_error(fmt::format("{}:{}: malformed row", csv.string(), n));
    p = end + 1;
    const double north = std::strtod(p, &end);
    if (end == p || *end != ',') throw std::runtime_error(fmt::format("{}:{}: malformed north_m", csv.string(), n));
    p = end + 1;
    const double east = std::strtod(p, &end);
    if (end == p || *end != ',') throw std::runtime_error(fmt::format("{}:{}: malformed east_m", csv.string(), n));
    out.push_back({north, east});
  }
  return out;
}

namespace {

SampleSummary summary_of(const std::vector<double>& v) { return summarize(v); }

nlohmann::json stats_json(const SampleSummary& s) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return nlohmann::json{{"n", s.n},         {"mean", num(s.mean)}, {"sd", num(s.sd)},
                        {"min", num(s.min)}, {"q1", num(s.q1)},     {"median", num(s.median)},
                        {"q3", num(s.q3)},   {"max", num(s.max)}};
}

/// Events up to `t_end_s` (a flight that ended earlier has none after its end).
std::vector<TimelineEvent> events_until(const std::vector<TimelineEvent>& ev, double t_end_s) {
  std::vector<TimelineEvent> out;
  for (const TimelineEvent& e : ev) {
    if (e.t_s < t_end_s) out.push_back(e);
  }
  return out;
}

bool same_events(const std::vector<TimelineEvent>& a, const std::vector<TimelineEvent>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].t_s != b[i].t_s || a[i].state != b[i].state || a[i].mask != b[i].mask) return false;
  }
  return true;
}

void check_timelines(ExperimentSummary& s) {
  for (const FlightResult& a : s.flights) {
    if (a.condition != Condition::Failure || a.outcome == FlightOutcome::Fault) continue;
    for (const FlightResult& b : s.flights) {
      if (&a == &b || b.seed != a.seed || b.condition != Condition::Failure || b.outcome == FlightOutcome::Fault) continue;
      const double t = std::min(a.duration_s, b.duration_s);
      if (!same_events(events_until(a.timeline, t), events_until(b.timeline, t))) {
        s.timeline_mismatches.push_back(a.id);
        break;
      }
    }
  }
}

std::string csv_num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string(); }

}  // namespace

ExperimentSummary summarize_experiment(const ExperimentDesign& design, const std::filesystem::path& flights_dir) {
  ExperimentSummary s;
  s.design = design;
  const std::vector<FlightSpec> all = enumerate_flights(design);
  for (std::size_t c = 0; c < design.controllers.size(); ++c) {
    for (const Condition cond : {Condition::Clean, Condition::Failure}) {
      ConfigSummary cs;
      cs.controller = design.controllers[c];
      cs.condition = cond;
      s.configurations.push_back(cs);
    }
  }
  std::vector<std::vector<std::vector<Point2>>> clean_tracks(design.controllers.size());
  for (const FlightSpec& f : all) {
    const std::string id = flight_id(design, f);
    std::optional<FlightResult> r = read_result(result_path(flights_dir, id));
    if (!r) {
      s.missing.push_back(id);
      continue;
    }
    ConfigSummary& cs = s.configurations[f.controller * 2 + (f.condition == Condition::Failure ? 1 : 0)];
    ++cs.n;
    if (r->outcome == FlightOutcome::Crash) ++cs.crashes;
    if (r->outcome == FlightOutcome::Fault) ++cs.faults;
    if (r->outcome == FlightOutcome::Completed && std::isfinite(r->dtw_m)) {
      ++cs.completed;
      cs.dtw_values_m.push_back(r->dtw_m);
      cs.dtw_norm_values_m.push_back(r->dtw_norm_m);
      if (f.condition == Condition::Clean) clean_tracks[f.controller].push_back(read_track(flights_dir / (id + ".csv")));
    }
    s.flights.push_back(std::move(*r));
  }
  check_timelines(s);
  for (ConfigSummary& cs : s.configurations) {
    cs.dtw_m = summary_of(cs.dtw_values_m);
    cs.dtw_norm_m = summary_of(cs.dtw_norm_values_m);
  }
  for (std::size_t c = 0; c < design.controllers.size(); ++c) {
    BaselineSummary b;
    b.controller = design.controllers[c];
    std::vector<double> dtw;
    for (const TrackPair& p : self_similarity(clean_tracks[c])) {
      dtw.push_back(p.result.distance_m);
      b.dtw_norm_values_m.push_back(p.result.mean_deviation_m());
    }
    b.pairs = dtw.size();
    b.dtw_m = summary_of(dtw);
    b.dtw_norm_m = summary_of(b.dtw_norm_values_m);
    s.baselines.push_back(std::move(b));
  }
  return s;
}

nlohmann::json to_json(const ExperimentSummary& s) {
  nlohmann::json configs = nlohmann::json::array();
  for (const ConfigSummary& c : s.configurations) {
    configs.push_back({{"controller", c.controller},
                       {"condition", to_string(c.condition)},
                       {"n", c.n},
                       {"completed", c.completed},
                       {"crashes", c.crashes},
                       {"faults", c.faults},
                       {"dtw_m", stats_json(c.dtw_m)},
                       {"dtw_norm_m", stats_json(c.dtw_norm_m)}});
  }
  nlohmann::json baselines = nlohmann::json::array();
  for (const BaselineSummary& b : s.baselines) {
    baselines.push_back({{"controller", b.controller},
                         {"pairs", b.pairs},
                         {"dtw_m", stats_json(b.dtw_m)},
                         {"dtw_norm_m", stats_json(b.dtw_norm_m)}});
  }
  nlohmann::json flights = nlohmann::json::array();
  for (const FlightResult& r : s.flights) flights.push_back(to_json(r));
  return nlohmann::json{{"design", to_json(s.design)},
                        {"configurations", configs},
                        {"self_similarity", baselines},
                        {"flights", flights},
                        {"missing", s.missing},
                        {"timeline_mismatches", s.timeline_mismatches}};
}

std::string summary_csv(const ExperimentSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out,
                 "controller,condition,n,completed,crashes,faults,dtw_mean_m,dtw_sd_m,dtw_q1_m,dtw_median_m,dtw_q3_m,"
                 "dtw_norm_mean_m,dtw_norm_sd_m,dtw_norm_q1_m,dtw_norm_median_m,dtw_norm_q3_m\n");
  auto row = [&](const std::string& ctrl, std::string_view cond, std::size_t n, std::size_t completed,
                 std::size_t crashes, std::size_t faults, const SampleSummary& d, const SampleSummary& dn) {
    fmt::format_to(out, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", ctrl, cond, n, completed, crashes, faults,
                   csv_num(d.mean), csv_num(d.sd), csv_num(d.q1), csv_num(d.median), csv_num(d.q3), csv_num(dn.mean),
                   csv_num(dn.sd), csv_num(dn.q1), csv_num(dn.median), csv_num(dn.q3));
  };
  for (const ConfigSummary& c : s.configurations) {
    row(c.controller, to_string(c.condition), c.n, c.completed, c.crashes, c.faults, c.dtw_m, c.dtw_norm_m);
  }
  for (const BaselineSummary& bl : s.baselines) {
    row(bl.controller, "clean self-similarity", bl.pairs, bl.pairs, 0, 0, bl.dtw_m, bl.dtw_norm_m);
  }
  return fmt::to_string(b);
}

std::string flights_csv(const ExperimentSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "id,controller,condition,seed,failure_seed,outcome,end_reason,duration_s,crash_time_s,distance_m,"
                      "mission_index,mission_finished,track_points,dtw_m,dtw_norm_m,failure_transitions\n");
  for (const FlightResult& r : s.flights) {
    fmt::format_to(out, "{},{},{},{},{},{},\"{}\",{:.3f},{},{:.1f},{},{},{},{},{},{}\n", r.id, r.controller,
                   to_string(r.condition), r.seed, r.failure_seed, to_string(r.outcome), r.end_reason, r.duration_s,
                   csv_num(r.crash_time_s), r.distance_m, r.mission_index, r.mission_finished ? 1 : 0, r.track_points,
                   csv_num(r.dtw_m), csv_num(r.dtw_norm_m), r.timeline.size());
  }
  return fmt::to_string(b);
}

std::string summary_table(const ExperimentSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  auto num = [](double v, int prec) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, prec) : std::string("-"); };
  fmt::format_to(out, "{:<10} {:<22} {:>3} {:>7} {:>6} {:>12} {:>12} {:>10} {:>10}\n", "controller", "condition", "n",
                 "crashes", "faults", "DTW mean km", "DTW sd km", "DTW/|pi| m", "sd m");
  for (const ConfigSummary& c : s.configurations) {
    fmt::format_to(out, "{:<10} {:<22} {:>3} {:>7} {:>6} {:>12} {:>12} {:>10} {:>10}\n", c.controller,
                   to_string(c.condition), c.n, c.crashes, c.faults, num(c.dtw_m.mean / 1000.0, 2),
                   num(c.dtw_m.sd / 1000.0, 2), num(c.dtw_norm_m.mean, 2), num(c.dtw_norm_m.sd, 2));
  }
  for (const BaselineSummary& bl : s.baselines) {
    fmt::format_to(out, "{:<10} {:<22} {:>3} {:>7} {:>6} {:>12} {:>12} {:>10} {:>10}\n", bl.controller,
                   "clean self-similarity", bl.pairs, "", "", num(bl.dtw_m.mean / 1000.0, 2),
                   num(bl.dtw_m.sd / 1000.0, 2), num(bl.dtw_norm_m.mean, 2), num(bl.dtw_norm_m.sd, 2));
  }
  if (!s.timeline_mismatches.empty()) {
    fmt::format_to(out, "WARNING: failure timelines differ between controllers: {}\n", fmt::join(s.timeline_mismatches, ", "));
  }
  if (!s.missing.empty()) fmt::format_to(out, "missing: {} flight(s) without a result\n", s.missing.size());
  return fmt::to_string(b);
}

}  // namespace sim::experiment
