// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_report.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_component.hpp"
#include "sim/experiment/controller_spec.hpp"
#include "sim/report/html_report.hpp"
#include "sim/report/timeline_figure.hpp"

namespace sim::experiment {

namespace {

/// At most `max_points` of a track, evenly spaced, last point kept (keeps the page small).
std::vector<report::EastNorth> thin(const std::vector<Point2>& t, std::size_t max_points) {
  std::vector<report::EastNorth> out;
  if (t.empty()) return out;
  const std::size_t step = std::max<std::size_t>(1, (t.size() + max_points - 1) / max_points);
  for (std::size_t i = 0; i < t.size(); i += step) out.emplace_back(t[i].y, t[i].x);
  out.emplace_back(t.back().y, t.back().x);
  return out;
}

std::string fmt_num(double v, int prec) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, prec) : "-";
}

}  // namespace

std::filesystem::path write_experiment_report(const ExperimentSummary& s,
                                              const ExperimentPlan& plan,
                                              const std::filesystem::path& flights_dir,
                                              const std::filesystem::path& report_dir) {
  const ExperimentDesign& d = s.design;
  const std::vector<ResolvedController> rc = resolve_controllers(d);
  std::map<std::string, std::string> labels;
  for (const ResolvedController& c : rc) labels[c.name] = c.label;
  auto label_of = [&](const std::string& name) {
    const auto it = labels.find(name);
    return it == labels.end() ? name : it->second;
  };
  std::vector<std::string> cond_names;
  for (const ConditionDef& k : d.conditions) cond_names.push_back(k.name);
  const std::size_t nk = d.conditions.size();
  report::ReportData r;
  r.title = "Compound actuator failures: ensemble report";
  r.subtitle = fmt::format(
      "{} controller configurations x {{{}}} x {} seeds = {} flights; plan '{}'", rc.size(),
      fmt::join(cond_names, ", "), d.seed_count, rc.size() * nk * d.seed_count, d.plan);
  std::vector<std::string> ctrl_names;
  for (const ResolvedController& c : rc) {
    std::vector<std::string> ps;
    for (const auto& [n, v] : c.params) ps.push_back(fmt::format("{}={}", n, v));
    ctrl_names.push_back(fmt::format("{} ({})", c.name, fmt::join(ps, " ")));
  }
  r.design_lines.push_back(fmt::format("controllers: {}", fmt::join(ctrl_names, "; ")));
  for (const ConditionDef& k : d.conditions) {
    std::vector<std::string> ps;
    for (const auto& [n, v] : k.params) ps.push_back(fmt::format("{}={}", n, v));
    r.design_lines.push_back(
        fmt::format("condition {}: {}{}{}", k.name, k.failure ? "failure switch on" : "no failures",
                    k.profile.empty() ? "" : ", profile " + k.profile,
                    ps.empty() ? "" : fmt::format(", {}", fmt::join(ps, " "))));
  }
  if (!d.params.empty()) {
    std::vector<std::string> ps;
    for (const auto& [n, v] : d.params) ps.push_back(fmt::format("{}={}", n, v));
    r.design_lines.push_back(fmt::format("every flight: {}", fmt::join(ps, " ")));
  }
  r.design_lines.push_back(fmt::format(
      "seeds {} .. {}; the failure switch (RC ch 8) is on from {:g} s in every failure "
      "flight; FW_AF_SEED derives from the seed, so all controllers meet the same sequence",
      d.first_seed, d.first_seed + d.seed_count - 1, d.failure_on_s));
  r.design_lines.push_back(fmt::format(
      "longest flight {:g} s; wind N {:g} E {:g} m/s; turbulence W20 {:g} m/s; track "
      "sampled at {:g} Hz for DTW",
      d.duration_s, d.wind_north_m_s, d.wind_east_m_s, d.turbulence_w20_m_s, d.track_rate_hz));
  r.design_lines.push_back(
      "DTW: plan resampled by arc length to the track's length, Euclidean cell cost in metres "
      "(sum, m); DTW / |pi| is the mean matched deviation (m). Crashed flights have no DTW and are "
      "counted apart.");
  if (!s.missing.empty())
    r.design_lines.push_back(
        fmt::format("{} flight(s) missing from this output", s.missing.size()));

  std::vector<report::EastNorth> plan_en;
  for (const Point2& p : plan.polyline) plan_en.emplace_back(p.y, p.x);
  std::map<std::string, std::size_t> panel_of;
  for (const ResolvedController& c : rc) {
    for (const std::string& cond : cond_names) {
      panel_of[c.name + "_" + cond] = r.panels.size();
      r.panels.push_back({fmt::format("{}, {}", c.label, cond),
                          fmt::format("paths_{}_{}", c.name, cond),
                          plan_en,
                          {}});
    }
  }
  // Timeline per seed: from the failure flight that lasted longest (a crash cuts a timeline short).
  // The first failure condition's timelines (another condition may change the chain's
  // parameters), and those of each further failure condition in which a sensor failed (the joint
  // chain is another chain: its sensor failures are drawn beside the actuators').
  std::uint16_t failed = 0;  // every component that failed in any flight of the run
  std::map<std::string, std::uint16_t> failed_in;
  for (const FlightResult& f : s.flights) {
    for (const TimelineEvent& e : f.timeline) {
      failed |= e.components;
      failed_in[f.condition] |= e.components;
    }
  }
  std::vector<std::string> drawn;
  for (const ConditionDef& k : d.conditions) {
    if (k.failure && (drawn.empty() || (failed_in[k.name] & fc::kSensorComponents) != 0))
      drawn.push_back(k.name);
  }
  std::map<std::pair<std::size_t, std::uint64_t>, const FlightResult*> longest;
  for (const FlightResult& f : s.flights) {
    const std::filesystem::path csv = flights_dir / (f.id + ".csv");
    if (f.outcome != FlightOutcome::Fault && std::filesystem::exists(csv)) {
      report::FlownPath p{fmt::format("seed {}", f.seed), thin(read_track(csv), 1500),
                          f.outcome == FlightOutcome::Crash};
      r.panels[panel_of.at(f.controller + "_" + f.condition)].flights.push_back(std::move(p));
    }
    const auto k = std::find(drawn.begin(), drawn.end(), f.condition);
    if (k != drawn.end()) {
      const FlightResult*& best = longest[{static_cast<std::size_t>(k - drawn.begin()), f.seed}];
      if (best == nullptr || f.duration_s > best->duration_s) best = &f;
    }
  }
  r.timeline_lanes = report::component_lanes(failed);
  r.duration_s = 0.0;
  for (const auto& [key, f] : longest) {
    const std::string label = drawn.size() == 1
                                  ? fmt::format("seed {}", key.second)
                                  : fmt::format("{}, seed {}", drawn[key.first], key.second);
    report::TimelineRow row{label, d.failure_on_s, f->duration_s, {}};
    double t = d.failure_on_s;
    std::uint16_t components = 0;
    for (const TimelineEvent& e : f->timeline) {
      if (e.t_s > t && components != 0) row.spans.push_back({t, e.t_s, components});
      t = e.t_s;
      components = e.components;
    }
    if (components != 0 && f->duration_s > t) row.spans.push_back({t, f->duration_s, components});
    r.duration_s = std::max(r.duration_s, f->duration_s);
    r.timeline.push_back(std::move(row));
  }
  if (r.duration_s <= 0.0) r.duration_s = d.duration_s;

  std::vector<std::string> series = cond_names;
  series.push_back("clean vs clean (baseline)");
  report::BoxPlotData sum{"DTW of flown path vs plan", "DTW sum (km)", "box_dtw", {}, series, {}};
  report::BoxPlotData norm{"DTW / warping path length",
                           "mean matched deviation DTW/|\u03c0| (m)",
                           "box_dtw_norm",
                           {},
                           series,
                           {}};
  for (std::size_t c = 0; c < rc.size(); ++c) {
    sum.categories.push_back(rc[c].label);
    norm.categories.push_back(rc[c].label);
    std::vector<std::vector<double>> sv, nv;
    for (std::size_t k = 0; k < nk; ++k) {
      const ConfigSummary& cs = s.configurations[c * nk + k];
      std::vector<double> km;
      for (const double v : cs.dtw_values_m) km.push_back(v / 1000.0);
      sv.push_back(km);
      nv.push_back(cs.dtw_norm_values_m);
    }
    const BaselineSummary& b = s.baselines[c];
    sv.push_back(
        {});  // the baseline's DTW sum compares two flights, not a plan: shown normalised only
    nv.push_back(b.dtw_norm_values_m);
    sum.values.push_back(sv);
    norm.values.push_back(nv);
  }
  sum.series.pop_back();
  for (auto& v : sum.values) v.pop_back();
  r.box_plots = {norm, sum};

  r.table.push_back({"controller", "condition", "n", "crashes", "faults", "DTW mean (km)",
                     "DTW sd (km)", "DTW median (km)", "DTW/|\u03c0| mean (m)",
                     "DTW/|\u03c0| sd (m)", "DTW/|\u03c0| median (m)", "DTW/|\u03c0| IQR (m)"});
  for (const ConfigSummary& c : s.configurations) {
    r.table.push_back({label_of(c.controller), c.condition, std::to_string(c.n),
                       std::to_string(c.crashes), std::to_string(c.faults),
                       fmt_num(c.dtw_m.mean / 1000.0, 2), fmt_num(c.dtw_m.sd / 1000.0, 2),
                       fmt_num(c.dtw_m.median / 1000.0, 2), fmt_num(c.dtw_norm_m.mean, 2),
                       fmt_num(c.dtw_norm_m.sd, 2), fmt_num(c.dtw_norm_m.median, 2),
                       fmt_num(c.dtw_norm_m.q1, 2) + " .. " + fmt_num(c.dtw_norm_m.q3, 2)});
  }
  for (const BaselineSummary& b : s.baselines) {
    r.table.push_back({label_of(b.controller), "clean vs clean", std::to_string(b.pairs) + " pairs",
                       "", "", fmt_num(b.dtw_m.mean / 1000.0, 2), fmt_num(b.dtw_m.sd / 1000.0, 2),
                       fmt_num(b.dtw_m.median / 1000.0, 2), fmt_num(b.dtw_norm_m.mean, 2),
                       fmt_num(b.dtw_norm_m.sd, 2), fmt_num(b.dtw_norm_m.median, 2),
                       fmt_num(b.dtw_norm_m.q1, 2) + " .. " + fmt_num(b.dtw_norm_m.q3, 2)});
  }
  // Paired differences per seed: DTW (km) for failure - clean and for each controller - reference.
  for (const std::string_view kind : {"failure - clean", "controller - reference"}) {
    report::PairedFigureData fig{
        fmt::format("Paired DTW differences per seed: {}", kind),
        "difference of DTW (km)",
        kind == "failure - clean" ? "paired_failure_clean" : "paired_vs_reference",
        {}};
    for (const PairedComparison& p : s.paired) {
      if (p.kind != kind || p.metric != "dtw_m") continue;
      report::PairedRow row;
      row.label = kind == "failure - clean"
                      ? fmt::format("{}: {} minus clean", label_of(p.controller), p.condition)
                      : fmt::format("{}: minus {}: in {}", label_of(p.controller),
                                    label_of(p.b.substr(0, p.b.find(" in "))), p.condition);
      for (std::size_t i = 0; i < p.differences.size(); ++i) {
        row.differences.push_back(p.differences[i] / 1000.0);
        row.seeds.push_back(fmt::format("seed {}", p.seeds[i]));
      }
      row.mean = p.mean / 1000.0;
      row.ci_lo = p.ci95.lo / 1000.0;
      row.ci_hi = p.ci95.hi / 1000.0;
      row.significant = p.significant;
      fig.rows.push_back(std::move(row));
    }
    if (!fig.rows.empty()) r.paired_figures.push_back(std::move(fig));
  }
  for (const bool sig : {true, false}) {
    for (const PairedComparison& p : s.paired) {
      if (p.significant == sig && (sig || p.metric == "dtw_m")) r.findings.push_back(p.words);
    }
  }
  r.findings.push_back(fmt::format(
      "Bootstrap: {} resamples of the seeds' differences (fixed seed {}), percentile 95% "
      "interval of the mean; Wilcoxon signed-rank, two-sided, exact, zeros dropped and ties "
      "given mean ranks. Only seeds where both flights finished are paired. Non-significant "
      "comparisons of the other metrics are in summary.json and paired.csv.",
      kBootstrapResamples, kBootstrapSeed));
  for (const ConditionRanking& cr : s.ranking) {
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < cr.order.size(); ++i) {
      parts.push_back(fmt::format("{}. {} ({} crashes, median DTW {} km)", i + 1,
                                  label_of(cr.order[i].controller), cr.order[i].crashes,
                                  fmt_num(cr.order[i].median_dtw_m / 1000.0, 2)));
    }
    r.ranking.push_back(fmt::format("{}: {}", cr.condition, fmt::join(parts, ", ")));
  }
  if (!r.ranking.empty())
    r.ranking.push_back(
        "Rule: fewest crashes first, then the lower median DTW over the flights that finished.");
  r.crash_table.push_back({"flight", "controller", "condition", "seed", "crash time (s)",
                           "failure state", "failed actuators"});
  for (const FlightResult& f : s.flights) {
    if (f.outcome != FlightOutcome::Crash) continue;
    r.crash_table.push_back({f.id, label_of(f.controller), f.condition, std::to_string(f.seed),
                             fmt_num(f.crash_time_s, 1), std::to_string(f.crash_state),
                             mask_names(f.crash_mask)});
  }
  return report::write_report(report_dir, r);
}

}  // namespace sim::experiment
