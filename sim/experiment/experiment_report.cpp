// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_report.hpp"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "shared/core/actuator.hpp"
#include "sim/experiment/controller_spec.hpp"
#include "sim/report/html_report.hpp"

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

std::string fmt_num(double v, int prec) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, prec) : "-"; }

std::string label_of(const std::string& name) {
  const auto c = controller_by_name(name);
  return c ? c->label : name;
}

}  // namespace

std::filesystem::path write_experiment_report(const ExperimentSummary& s, const ExperimentPlan& plan,
                                              const std::filesystem::path& flights_dir,
                                              const std::filesystem::path& report_dir) {
  const ExperimentDesign& d = s.design;
  report::ReportData r;
  r.title = "Compound actuator failures: ensemble report";
  r.subtitle = fmt::format("{} controllers x {{clean, failure}} x {} seeds = {} flights; plan '{}'", d.controllers.size(),
                           d.seed_count, d.controllers.size() * 2 * d.seed_count, d.plan);
  r.design_lines.push_back(fmt::format("controllers: {}", fmt::join(d.controllers, ", ")));
  r.design_lines.push_back(fmt::format("seeds {} .. {}; the failure switch (RC ch 8) is on from {:g} s in every failure "
                                       "flight; FW_AF_SEED derives from the seed, so all controllers meet the same sequence",
                                       d.first_seed, d.first_seed + d.seed_count - 1, d.failure_on_s));
  r.design_lines.push_back(fmt::format("longest flight {:g} s; wind N {:g} E {:g} m/s; turbulence W20 {:g} m/s; track "
                                       "sampled at {:g} Hz for DTW",
                                       d.duration_s, d.wind_north_m_s, d.wind_east_m_s, d.turbulence_w20_m_s, d.track_rate_hz));
  r.design_lines.push_back("DTW: plan resampled by arc length to the track's length, Euclidean cell cost in metres "
                           "(sum, m); DTW / |pi| is the mean matched deviation (m). Crashed flights have no DTW and are "
                           "counted apart.");
  if (!s.missing.empty()) r.design_lines.push_back(fmt::format("{} flight(s) missing from this output", s.missing.size()));

  std::vector<report::EastNorth> plan_en;
  for (const Point2& p : plan.polyline) plan_en.emplace_back(p.y, p.x);
  std::map<std::string, std::size_t> panel_of;
  for (const std::string& c : d.controllers) {
    for (const Condition cond : {Condition::Clean, Condition::Failure}) {
      panel_of[c + "_" + std::string(to_string(cond))] = r.panels.size();
      r.panels.push_back({fmt::format("{}, {}", label_of(c), to_string(cond)),
                          fmt::format("paths_{}_{}", c, to_string(cond)), plan_en, {}});
    }
  }
  // Timeline per seed: from the failure flight that lasted longest (a crash cuts a timeline short).
  std::map<std::uint64_t, const FlightResult*> longest;
  for (const FlightResult& f : s.flights) {
    const std::filesystem::path csv = flights_dir / (f.id + ".csv");
    if (f.outcome != FlightOutcome::Fault && std::filesystem::exists(csv)) {
      report::FlownPath p{fmt::format("seed {}", f.seed), thin(read_track(csv), 1500), f.outcome == FlightOutcome::Crash};
      r.panels[panel_of.at(f.controller + "_" + std::string(to_string(f.condition)))].flights.push_back(std::move(p));
    }
    if (f.condition == Condition::Failure) {
      const FlightResult*& best = longest[f.seed];
      if (best == nullptr || f.duration_s > best->duration_s) best = &f;
    }
  }
  for (const std::string_view n : fc::kActuatorNames) r.actuator_names.emplace_back(n);
  r.duration_s = 0.0;
  for (const auto& [seed, f] : longest) {
    report::TimelineRow row{fmt::format("seed {}", seed), d.failure_on_s, f->duration_s, {}};
    double t = d.failure_on_s;
    std::uint8_t mask = 0;
    for (const TimelineEvent& e : f->timeline) {
      if (e.t_s > t && mask != 0) row.spans.push_back({t, e.t_s, mask});
      t = e.t_s;
      mask = e.mask;
    }
    if (mask != 0 && f->duration_s > t) row.spans.push_back({t, f->duration_s, mask});
    r.duration_s = std::max(r.duration_s, f->duration_s);
    r.timeline.push_back(std::move(row));
  }
  if (r.duration_s <= 0.0) r.duration_s = d.duration_s;

  report::BoxPlotData sum{"DTW of flown path vs plan", "DTW sum (km)", "box_dtw", {}, {"clean", "failure", "clean vs clean (baseline)"}, {}};
  report::BoxPlotData norm{"DTW / warping path length", "mean matched deviation DTW/|\u03c0| (m)", "box_dtw_norm", {},
                           {"clean", "failure", "clean vs clean (baseline)"}, {}};
  for (std::size_t c = 0; c < d.controllers.size(); ++c) {
    sum.categories.push_back(label_of(d.controllers[c]));
    norm.categories.push_back(label_of(d.controllers[c]));
    std::vector<std::vector<double>> sv, nv;
    for (std::size_t k = 0; k < 2; ++k) {
      const ConfigSummary& cs = s.configurations[c * 2 + k];
      std::vector<double> km;
      for (const double v : cs.dtw_values_m) km.push_back(v / 1000.0);
      sv.push_back(km);
      nv.push_back(cs.dtw_norm_values_m);
    }
    const BaselineSummary& b = s.baselines[c];
    sv.push_back({});  // the baseline's DTW sum compares two flights, not a plan: shown normalised only
    nv.push_back(b.dtw_norm_values_m);
    sum.values.push_back(sv);
    norm.values.push_back(nv);
  }
  sum.series.pop_back();
  for (auto& v : sum.values) v.pop_back();
  r.box_plots = {norm, sum};

  r.table.push_back({"controller", "condition", "n", "crashes", "faults", "DTW mean (km)", "DTW sd (km)",
                     "DTW median (km)", "DTW/|\u03c0| mean (m)", "DTW/|\u03c0| sd (m)", "DTW/|\u03c0| median (m)",
                     "DTW/|\u03c0| IQR (m)"});
  for (const ConfigSummary& c : s.configurations) {
    r.table.push_back({label_of(c.controller), std::string(to_string(c.condition)), std::to_string(c.n),
                       std::to_string(c.crashes), std::to_string(c.faults), fmt_num(c.dtw_m.mean / 1000.0, 2),
                       fmt_num(c.dtw_m.sd / 1000.0, 2), fmt_num(c.dtw_m.median / 1000.0, 2), fmt_num(c.dtw_norm_m.mean, 2),
                       fmt_num(c.dtw_norm_m.sd, 2), fmt_num(c.dtw_norm_m.median, 2),
                       fmt_num(c.dtw_norm_m.q1, 2) + " .. " + fmt_num(c.dtw_norm_m.q3, 2)});
  }
  for (const BaselineSummary& b : s.baselines) {
    r.table.push_back({label_of(b.controller), "clean vs clean", std::to_string(b.pairs) + " pairs", "", "",
                       fmt_num(b.dtw_m.mean / 1000.0, 2), fmt_num(b.dtw_m.sd / 1000.0, 2),
                       fmt_num(b.dtw_m.median / 1000.0, 2), fmt_num(b.dtw_norm_m.mean, 2), fmt_num(b.dtw_norm_m.sd, 2),
                       fmt_num(b.dtw_norm_m.median, 2), fmt_num(b.dtw_norm_m.q1, 2) + " .. " + fmt_num(b.dtw_norm_m.q3, 2)});
  }
  return report::write_report(report_dir, r);
}

}  // namespace sim::experiment
