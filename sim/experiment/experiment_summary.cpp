// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_summary.hpp"

#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

#include "shared/core/actuator.hpp"
#include "sim/dtw/track_comparison.hpp"
#include "sim/experiment/ensemble_runner.hpp"

namespace sim::experiment {

std::string mask_names(std::uint8_t mask) {
  std::string out;
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
    if ((mask & (1U << i)) != 0)
      out += (out.empty() ? "" : "+") + std::string(fc::kActuatorNames[i]);
  }
  return out.empty() ? "none" : out;
}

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
    if (end == p || *end != ',')
      throw std::runtime_error(fmt::format("{}:{}: malformed row", csv.string(), n));
    p = end + 1;
    const double north = std::strtod(p, &end);
    if (end == p || *end != ',')
      throw std::runtime_error(fmt::format("{}:{}: malformed north_m", csv.string(), n));
    p = end + 1;
    const double east = std::strtod(p, &end);
    if (end == p || *end != ',')
      throw std::runtime_error(fmt::format("{}:{}: malformed east_m", csv.string(), n));
    out.push_back({north, east});
  }
  return out;
}

namespace {

nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json stats_json(const SampleSummary& s) {
  return nlohmann::json{{"n", s.n},          {"mean", num(s.mean)}, {"sd", num(s.sd)},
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
    if (a[i].t_s != b[i].t_s || a[i].state != b[i].state || a[i].mask != b[i].mask ||
        a[i].components != b[i].components)
      return false;
  }
  return true;
}

bool is_failure_condition(const ExperimentDesign& d, const std::string& condition) {
  for (const ConditionDef& c : d.conditions) {
    if (c.name == condition) return c.failure;
  }
  return false;
}

void check_timelines(ExperimentSummary& s) {
  for (const FlightResult& a : s.flights) {
    if (!is_failure_condition(s.design, a.condition) || a.outcome == FlightOutcome::Fault) continue;
    for (const FlightResult& b : s.flights) {
      if (&a == &b || b.seed != a.seed || b.condition != a.condition ||
          b.outcome == FlightOutcome::Fault)
        continue;
      const double t = std::min(a.duration_s, b.duration_s);
      if (!same_events(events_until(a.timeline, t), events_until(b.timeline, t))) {
        s.timeline_mismatches.push_back(a.id);
        break;
      }
    }
  }
}

std::string csv_num(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string();
}

std::string signed_num(double v, std::string_view unit) {
  if (!std::isfinite(v)) return "-";
  if (unit.empty()) return fmt::format("{:+.3f}", v);
  return fmt::format("{:+.1f} {}", v, unit);
}

std::vector<double> finite_values(const std::vector<const FlightResult*>& rs,
                                  double FlightResult::*field) {
  std::vector<double> out;
  for (const FlightResult* r : rs) {
    if (std::isfinite(r->*field)) out.push_back(r->*field);
  }
  return out;
}

}  // namespace

PairedComparison compare_paired(std::string kind, const MetricDef& m,
                                const std::vector<const FlightResult*>& a,
                                const std::vector<const FlightResult*>& b) {
  PairedComparison p;
  p.kind = std::move(kind);
  p.metric = std::string(m.key);
  for (const FlightResult* x : a) {
    if (x->outcome != FlightOutcome::Completed || !std::isfinite(x->*m.field)) continue;
    for (const FlightResult* y : b) {
      if (y->seed != x->seed || y->outcome != FlightOutcome::Completed ||
          !std::isfinite(y->*m.field))
        continue;
      p.seeds.push_back(x->seed);
      p.differences.push_back(x->*m.field - y->*m.field);
      break;
    }
  }
  const SampleSummary ss = summarize(p.differences);
  p.mean = ss.mean;
  p.median = ss.median;
  p.ci95 = bootstrap_mean_ci95(p.differences);
  p.wilcoxon = wilcoxon_signed_rank(p.differences);
  p.significant = p.wilcoxon.n > 0 && p.wilcoxon.p_value < 0.05;
  return p;
}

namespace {

void describe(PairedComparison& p, const MetricDef& m) {
  const std::string ci =
      fmt::format("95% CI {} .. {}", signed_num(p.ci95.lo, m.unit), signed_num(p.ci95.hi, m.unit));
  const bool excludes0 = p.ci95.lo > 0.0 || p.ci95.hi < 0.0;
  std::string verdict;
  if (p.wilcoxon.n == 0) {
    verdict = "no difference in any pair";
  } else if (p.significant) {
    verdict = fmt::format("significant (Wilcoxon p = {:.3g}): {} is {} than {}", p.wilcoxon.p_value,
                          p.a, p.mean > 0.0 ? "higher (worse)" : "lower (better)", p.b);
  } else {
    verdict = fmt::format("not significant (Wilcoxon p = {:.3g})", p.wilcoxon.p_value);
  }
  p.words = fmt::format("{}: {} minus {}: mean {} over {} seeds ({}{}), {}", m.label, p.a, p.b,
                        signed_num(p.mean, m.unit), p.differences.size(), ci,
                        excludes0 ? ", excludes 0" : "", verdict);
}

}  // namespace

ExperimentSummary summarize_experiment(const ExperimentDesign& design,
                                       const std::filesystem::path& flights_dir) {
  ExperimentSummary s;
  s.design = design;
  const std::vector<ResolvedController> rc = resolve_controllers(design);
  const std::size_t nk = design.conditions.size();
  for (const ResolvedController& c : rc) {
    for (const ConditionDef& k : design.conditions) {
      ConfigSummary cs;
      cs.controller = c.name;
      cs.condition = k.name;
      s.configurations.push_back(cs);
    }
  }
  const std::optional<std::size_t> clean = clean_condition(design);
  std::vector<std::vector<std::vector<Point2>>> clean_tracks(rc.size());
  const std::vector<FlightSpec> all = enumerate_flights(design);
  std::vector<std::size_t> config_of;
  for (const FlightSpec& f : all) {
    const std::string id =
        flight_id(rc[f.controller].name, design.conditions[f.condition].name, f.seed);
    std::optional<FlightResult> r = read_result(result_path(flights_dir, id));
    if (!r) {
      s.missing.push_back(id);
      continue;
    }
    ConfigSummary& cs = s.configurations[f.controller * nk + f.condition];
    ++cs.n;
    if (r->outcome == FlightOutcome::Crash) {
      ++cs.crashes;
      s.crashed.push_back(id);
    }
    if (r->outcome == FlightOutcome::Fault) {
      ++cs.faults;
      s.faulted.push_back(id);
    }
    if (design.conditions[f.condition].failure && r->outcome != FlightOutcome::Fault &&
        r->duration_s <= design.failure_on_s) {
      s.switch_never_on.push_back(id);
    }
    if (r->outcome == FlightOutcome::Completed && std::isfinite(r->dtw_m)) {
      ++cs.completed;
      cs.dtw_values_m.push_back(r->dtw_m);
      cs.dtw_norm_values_m.push_back(r->dtw_norm_m);
      if (clean && f.condition == *clean)
        clean_tracks[f.controller].push_back(read_track(flights_dir / (id + ".csv")));
    }
    config_of.push_back(f.controller * nk + f.condition);
    s.flights.push_back(std::move(*r));
  }
  check_timelines(s);
  std::vector<std::vector<const FlightResult*>> by_config(s.configurations.size());
  for (std::size_t i = 0; i < s.flights.size(); ++i)
    by_config[config_of[i]].push_back(&s.flights[i]);
  for (std::size_t c = 0; c < s.configurations.size(); ++c) {
    ConfigSummary& cs = s.configurations[c];
    cs.dtw_m = summarize(cs.dtw_values_m);
    cs.dtw_norm_m = summarize(cs.dtw_norm_values_m);
    std::vector<const FlightResult*> done;
    for (const FlightResult* r : by_config[c]) {
      if (r->outcome == FlightOutcome::Completed) done.push_back(r);
    }
    for (std::size_t m = 0; m < kMetrics.size(); ++m)
      cs.metrics[m] = summarize(finite_values(done, kMetrics[m].field));
  }
  for (std::size_t c = 0; c < rc.size(); ++c) {
    BaselineSummary b;
    b.controller = rc[c].name;
    std::vector<double> dtw;
    for (const TrackPair& p : self_similarity(clean_tracks[c])) {
      dtw.push_back(p.result.distance_m);
      b.dtw_norm_values_m.push_back(p.result.mean_deviation_m());
    }
    b.pairs = dtw.size();
    b.dtw_m = summarize(dtw);
    b.dtw_norm_m = summarize(b.dtw_norm_values_m);
    s.baselines.push_back(std::move(b));
  }
  // Paired comparisons: every failure condition against the clean one, per controller; every
  // controller against the reference, per condition.
  auto name_of = [&](std::size_t c, std::size_t k) {
    return fmt::format("{} in {}", rc[c].name, design.conditions[k].name);
  };
  for (const MetricDef& m : kMetrics) {
    if (clean) {
      for (std::size_t c = 0; c < rc.size(); ++c) {
        for (std::size_t k = 0; k < nk; ++k) {
          if (!design.conditions[k].failure) continue;
          PairedComparison p = compare_paired("failure - clean", m, by_config[c * nk + k],
                                              by_config[c * nk + *clean]);
          if (p.differences.empty()) continue;
          p.controller = rc[c].name;
          p.condition = design.conditions[k].name;
          p.a = name_of(c, k);
          p.b = name_of(c, *clean);
          describe(p, m);
          s.paired.push_back(std::move(p));
        }
      }
    }
    const std::size_t ref = reference_index(design, rc);
    for (std::size_t k = 0; k < nk; ++k) {
      for (std::size_t c = 0; c < rc.size(); ++c) {
        if (c == ref) continue;
        PairedComparison p = compare_paired("controller - reference", m, by_config[c * nk + k],
                                            by_config[ref * nk + k]);
        if (p.differences.empty()) continue;
        p.controller = rc[c].name;
        p.condition = design.conditions[k].name;
        p.a = name_of(c, k);
        p.b = name_of(ref, k);
        describe(p, m);
        s.paired.push_back(std::move(p));
      }
    }
  }
  for (std::size_t k = 0; k < nk; ++k) {
    ConditionRanking cr{design.conditions[k].name, {}};
    for (std::size_t c = 0; c < rc.size(); ++c) {
      const ConfigSummary& cs = s.configurations[c * nk + k];
      cr.order.push_back({cs.controller, cs.crashes, cs.completed, cs.dtw_m.median});
    }
    std::stable_sort(cr.order.begin(), cr.order.end(), [](const RankEntry& a, const RankEntry& b) {
      if (a.crashes != b.crashes) return a.crashes < b.crashes;
      const bool fa = std::isfinite(a.median_dtw_m);
      const bool fb = std::isfinite(b.median_dtw_m);
      if (fa != fb) return fa;
      return fa && a.median_dtw_m < b.median_dtw_m;
    });
    s.ranking.push_back(std::move(cr));
  }
  return s;
}

nlohmann::json to_json(const ExperimentSummary& s) {
  nlohmann::json configs = nlohmann::json::array();
  for (const ConfigSummary& c : s.configurations) {
    nlohmann::json j{{"controller", c.controller},
                     {"condition", c.condition},
                     {"n", c.n},
                     {"completed", c.completed},
                     {"crashes", c.crashes},
                     {"faults", c.faults},
                     {"dtw_m", stats_json(c.dtw_m)},
                     {"dtw_norm_m", stats_json(c.dtw_norm_m)}};
    nlohmann::json metrics = nlohmann::json::object();
    for (std::size_t m = 0; m < kMetrics.size(); ++m)
      metrics[std::string(kMetrics[m].key)] = stats_json(c.metrics[m]);
    j["metrics_completed"] = metrics;
    configs.push_back(j);
  }
  nlohmann::json baselines = nlohmann::json::array();
  for (const BaselineSummary& b : s.baselines) {
    baselines.push_back({{"controller", b.controller},
                         {"pairs", b.pairs},
                         {"dtw_m", stats_json(b.dtw_m)},
                         {"dtw_norm_m", stats_json(b.dtw_norm_m)}});
  }
  nlohmann::json paired = nlohmann::json::array();
  nlohmann::json findings = nlohmann::json::array();
  for (const PairedComparison& p : s.paired) {
    paired.push_back({{"kind", p.kind},
                      {"metric", p.metric},
                      {"a", p.a},
                      {"b", p.b},
                      {"controller", p.controller},
                      {"condition", p.condition},
                      {"seeds", p.seeds},
                      {"differences", p.differences},
                      {"mean", num(p.mean)},
                      {"median", num(p.median)},
                      {"ci95", {num(p.ci95.lo), num(p.ci95.hi)}},
                      {"bootstrap", {{"resamples", kBootstrapResamples}, {"seed", kBootstrapSeed}}},
                      {"wilcoxon",
                       {{"n", p.wilcoxon.n},
                        {"w_plus", p.wilcoxon.w_plus},
                        {"p", p.wilcoxon.p_value},
                        {"exact", p.wilcoxon.exact}}},
                      {"significant", p.significant},
                      {"words", p.words}});
    if (p.significant) findings.push_back(p.words);
  }
  nlohmann::json ranking = nlohmann::json::array();
  for (const ConditionRanking& r : s.ranking) {
    nlohmann::json order = nlohmann::json::array();
    for (const RankEntry& e : r.order) {
      order.push_back({{"controller", e.controller},
                       {"crashes", e.crashes},
                       {"completed", e.completed},
                       {"median_dtw_m", num(e.median_dtw_m)}});
    }
    ranking.push_back({{"condition", r.condition}, {"order", order}});
  }
  nlohmann::json crashes = nlohmann::json::array();
  for (const FlightResult& r : s.flights) {
    if (r.outcome != FlightOutcome::Crash) continue;
    crashes.push_back({{"id", r.id},
                       {"controller", r.controller},
                       {"condition", r.condition},
                       {"seed", r.seed},
                       {"t_s", num(r.crash_time_s)},
                       {"failure_state", r.crash_state},
                       {"failed", mask_names(r.crash_mask)}});
  }
  nlohmann::json flights = nlohmann::json::array();
  for (const FlightResult& r : s.flights) flights.push_back(to_json(r));
  return nlohmann::json{
      {"design", to_json(s.design)},
      {"configurations", configs},
      {"self_similarity", baselines},
      {"paired", paired},
      {"significant_findings", findings},
      {"ranking_rule", "fewest crashes first, then the lower median DTW over finished flights"},
      {"ranking", ranking},
      {"crashes", crashes},
      {"faults", s.faulted},
      {"switch_never_on", s.switch_never_on},
      {"flights", flights},
      {"missing", s.missing},
      {"timeline_mismatches", s.timeline_mismatches}};
}

std::string summary_csv(const ExperimentSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out,
                 "controller,condition,n,completed,crashes,faults,dtw_mean_m,dtw_sd_m,dtw_q1_m,dtw_"
                 "median_m,dtw_q3_m,"
                 "dtw_norm_mean_m,dtw_norm_sd_m,dtw_norm_q1_m,dtw_norm_median_m,dtw_norm_q3_m");
  for (std::size_t m = 2; m < kMetrics.size(); ++m)
    fmt::format_to(out, ",{0}_mean,{0}_median", kMetrics[m].key);
  fmt::format_to(out, ",dtw_minus_clean,dtw_minus_reference\n");
  // The paired DTW finding of a configuration in words ("" when it is not compared that way).
  auto finding = [&](const ConfigSummary& c, std::string_view kind) {
    for (const PairedComparison& p : s.paired) {
      if (p.kind != kind || p.metric != "dtw_m" || p.controller != c.controller ||
          p.condition != c.condition)
        continue;
      return fmt::format(
          "\"mean {:+.1f} m over {} seeds, 95% CI {:+.1f} .. {:+.1f} m, Wilcoxon p = {:.3g}, {}\"",
          p.mean, p.differences.size(), p.ci95.lo, p.ci95.hi, p.wilcoxon.p_value,
          p.significant ? "significant" : "not significant");
    }
    return std::string();
  };
  auto row = [&](const std::string& ctrl, std::string_view cond, std::size_t n,
                 std::size_t completed, std::size_t crashes, std::size_t faults,
                 const SampleSummary& d, const SampleSummary& dn) {
    fmt::format_to(out, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", ctrl, cond, n, completed,
                   crashes, faults, csv_num(d.mean), csv_num(d.sd), csv_num(d.q1),
                   csv_num(d.median), csv_num(d.q3), csv_num(dn.mean), csv_num(dn.sd),
                   csv_num(dn.q1), csv_num(dn.median), csv_num(dn.q3));
  };
  for (const ConfigSummary& c : s.configurations) {
    row(c.controller, c.condition, c.n, c.completed, c.crashes, c.faults, c.dtw_m, c.dtw_norm_m);
    for (std::size_t m = 2; m < kMetrics.size(); ++m) {
      fmt::format_to(out, ",{},{}", csv_num(c.metrics[m].mean), csv_num(c.metrics[m].median));
    }
    fmt::format_to(out, ",{},{}\n", finding(c, "failure - clean"),
                   finding(c, "controller - reference"));
  }
  for (const BaselineSummary& bl : s.baselines) {
    row(bl.controller, "clean self-similarity", bl.pairs, bl.pairs, 0, 0, bl.dtw_m, bl.dtw_norm_m);
    for (std::size_t m = 2; m < kMetrics.size(); ++m) fmt::format_to(out, ",,");
    fmt::format_to(out, ",,\n");
  }
  return fmt::to_string(b);
}

std::string paired_csv(const ExperimentSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(
      out,
      "kind,metric,a,b,pairs,mean,median,ci95_lo,ci95_hi,wilcoxon_n,wilcoxon_w_plus,wilcoxon_p,"
      "significant,words\n");
  for (const PairedComparison& p : s.paired) {
    fmt::format_to(out, "{},{},{},{},{},{},{},{},{},{},{},{},{},\"{}\"\n", p.kind, p.metric, p.a,
                   p.b, p.differences.size(), csv_num(p.mean), csv_num(p.median),
                   csv_num(p.ci95.lo), csv_num(p.ci95.hi), p.wilcoxon.n, csv_num(p.wilcoxon.w_plus),
                   csv_num(p.wilcoxon.p_value), p.significant ? 1 : 0, p.words);
  }
  return fmt::to_string(b);
}

std::string flights_csv(const ExperimentSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(
      out,
      "id,controller,condition,seed,failure_seed,outcome,end_reason,duration_s,crash_time_s,"
      "distance_m,"
      "mission_index,mission_finished,track_points,dtw_m,dtw_norm_m,failure_transitions,crash_"
      "state,"
      "crash_failed,rms_xtrack_m,max_xtrack_m,off_track_fraction,onset_deviation_m,onsets\n");
  for (const FlightResult& r : s.flights) {
    const bool crashed = r.outcome == FlightOutcome::Crash;
    fmt::format_to(
        out, "{},{},{},{},{},{},\"{}\",{:.3f},{},{:.1f},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
        r.id, r.controller, r.condition, r.seed, r.failure_seed, to_string(r.outcome), r.end_reason,
        r.duration_s, csv_num(r.crash_time_s), r.distance_m, r.mission_index,
        r.mission_finished ? 1 : 0, r.track_points, csv_num(r.dtw_m), csv_num(r.dtw_norm_m),
        r.timeline.size(), crashed ? std::to_string(r.crash_state) : std::string(),
        crashed ? mask_names(r.crash_mask) : "", csv_num(r.rms_xtrack_m), csv_num(r.max_xtrack_m),
        csv_num(r.off_track_fraction), csv_num(r.onset_deviation_m), r.onsets);
  }
  return fmt::to_string(b);
}

namespace {

/// Per condition and sensor fault (flights with sensor failures only): onsets, detections and
/// the delay from onset to detection; a detection without an onset is a false alarm. Empty when
/// no flight had a sensor fault, so an actuator-only experiment prints what it always printed.
std::string detection_table(const ExperimentSummary& s) {
  struct Row {
    std::size_t onsets = 0, detected = 0, false_alarms = 0;
    double sum_s = 0.0, max_s = 0.0;
  };
  std::vector<std::pair<std::string, Row>> rows;  // "condition fault", in first-seen order
  for (const FlightResult& r : s.flights) {
    for (const SensorDetection& d : r.detections) {
      const std::string key = fmt::format("{:<22} {:<20}", r.condition, d.fault);
      auto it =
          std::find_if(rows.begin(), rows.end(), [&](const auto& p) { return p.first == key; });
      if (it == rows.end()) it = rows.insert(rows.end(), {key, Row{}});
      Row& row = it->second;
      if (std::isnan(d.onset_s)) {
        ++row.false_alarms;
        continue;
      }
      ++row.onsets;
      if (std::isnan(d.detected_s)) continue;
      ++row.detected;
      const double delay = d.detected_s - d.onset_s;
      row.sum_s += delay;
      row.max_s = std::max(row.max_s, delay);
    }
  }
  if (rows.empty()) return {};
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(
      out, "\nsensor failure detection (delay from the sensor's first onset to its check):\n");
  fmt::format_to(out, "  {:<22} {:<20} {:>6} {:>8} {:>12} {:>13} {:>12}\n", "condition", "fault",
                 "onsets", "detected", "mean delay s", "max delay s", "false alarms");
  for (const auto& [key, row] : rows) {
    const auto n = static_cast<double>(row.detected);
    fmt::format_to(out, "  {} {:>6} {:>8} {:>12} {:>13} {:>12}\n", key, row.onsets, row.detected,
                   row.detected == 0 ? std::string("-") : fmt::format("{:.2f}", row.sum_s / n),
                   row.detected == 0 ? std::string("-") : fmt::format("{:.2f}", row.max_s),
                   row.false_alarms);
  }
  return fmt::to_string(b);
}

}  // namespace

std::string summary_table(const ExperimentSummary& s) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  auto numf = [](double v, int prec) {
    return std::isfinite(v) ? fmt::format("{:.{}f}", v, prec) : std::string("-");
  };
  std::size_t w = 10;
  for (const ConfigSummary& c : s.configurations) w = std::max(w, c.controller.size());
  fmt::format_to(out,
                 "{:<{}} {:<22} {:>3} {:>7} {:>6} {:>12} {:>12} {:>10} {:>10} {:>9} {:>9} {:>6}\n",
                 "controller", w, "condition", "n", "crashes", "faults", "DTW mean km", "DTW sd km",
                 "DTW/|pi| m", "sd m", "RMS xt m", "max xt m", ">20 m");
  for (const ConfigSummary& c : s.configurations) {
    fmt::format_to(
        out, "{:<{}} {:<22} {:>3} {:>7} {:>6} {:>12} {:>12} {:>10} {:>10} {:>9} {:>9} {:>6}\n",
        c.controller, w, c.condition, c.n, c.crashes, c.faults, numf(c.dtw_m.mean / 1000.0, 2),
        numf(c.dtw_m.sd / 1000.0, 2), numf(c.dtw_norm_m.mean, 2), numf(c.dtw_norm_m.sd, 2),
        numf(c.metrics[2].mean, 1), numf(c.metrics[3].mean, 1), numf(c.metrics[4].mean, 3));
  }
  for (const BaselineSummary& bl : s.baselines) {
    fmt::format_to(out, "{:<{}} {:<22} {:>3} {:>7} {:>6} {:>12} {:>12} {:>10} {:>10}\n",
                   bl.controller, w, "clean self-similarity", bl.pairs, "", "",
                   numf(bl.dtw_m.mean / 1000.0, 2), numf(bl.dtw_m.sd / 1000.0, 2),
                   numf(bl.dtw_norm_m.mean, 2), numf(bl.dtw_norm_m.sd, 2));
  }
  fmt::format_to(out, "{}", detection_table(s));
  fmt::format_to(out, "\nranking (fewest crashes, then lower median DTW over finished flights):\n");
  for (const ConditionRanking& r : s.ranking) {
    fmt::format_to(out, "  {}:", r.condition);
    for (std::size_t i = 0; i < r.order.size(); ++i) {
      fmt::format_to(out, " {}. {} ({} crashes, median DTW {} km)", i + 1, r.order[i].controller,
                     r.order[i].crashes, numf(r.order[i].median_dtw_m / 1000.0, 2));
    }
    fmt::format_to(out, "\n");
  }
  fmt::format_to(
      out, "\npaired DTW differences per seed (bootstrap 95% CI, exact Wilcoxon signed-rank):\n");
  for (const PairedComparison& p : s.paired) {
    if (p.metric == "dtw_m") fmt::format_to(out, "  {}\n", p.words);
  }
  std::size_t sig = 0;
  for (const PairedComparison& p : s.paired) sig += p.significant ? 1 : 0;
  fmt::format_to(out,
                 "  ({} of {} comparisons over all metrics significant at 5%; all in summary.json "
                 "and paired.csv)\n",
                 sig, s.paired.size());
  for (const FlightResult& r : s.flights) {
    if (r.outcome == FlightOutcome::Crash) {
      fmt::format_to(out, "crash: {} at {:.1f} s, failure state {} (failed: {})\n", r.id,
                     r.crash_time_s, r.crash_state, mask_names(r.crash_mask));
    }
  }
  if (!s.switch_never_on.empty()) {
    fmt::format_to(
        out,
        "WARNING: {} failure flight(s) ended before the failure switch came on at {:g} s ({}): for "
        "them the "
        "failure condition equals the clean one; lower --failure-on or fly a longer plan\n",
        s.switch_never_on.size(), s.design.failure_on_s, fmt::join(s.switch_never_on, ", "));
  }
  if (!s.timeline_mismatches.empty()) {
    fmt::format_to(out, "WARNING: failure timelines differ between controllers: {}\n",
                   fmt::join(s.timeline_mismatches, ", "));
  }
  if (!s.faulted.empty()) fmt::format_to(out, "faults: {}\n", fmt::join(s.faulted, ", "));
  if (!s.missing.empty())
    fmt::format_to(out, "missing: {} flight(s) without a result\n", s.missing.size());
  return fmt::to_string(b);
}

}  // namespace sim::experiment
