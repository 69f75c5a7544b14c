// SPDX-License-Identifier: MIT
// `fwsim failure fit FILE...`: the failure chain learnt from observed timelines (ULogs, timeline
// CSVs, labelled CSVs): the free transition matrix and the rule family with their intervals, the
// likelihood-ratio test between them, a table file and an experiment design.
#include "sim/failure/failure_fit_command.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "shared/failure/failure_chain.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_fit.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_log_reader.hpp"
#include "sim/failure/failure_model.hpp"
#include "sim/failure/failure_table_file.hpp"
#include "sim/failure/failure_timeline_csv.hpp"
#include "sim/io/output_file.hpp"

namespace sim::failure_cli {
namespace {

struct FitOptions {
  FailureModelOptions model;
  std::vector<std::string> files;
  double prior = 1.0;
  double max_gap_s = 0.0;  // 0: silence never splits (the experiment logs on change)
  std::size_t bootstrap = 999;
  std::string table_out;
  std::string design_out;
  bool json = false;
  std::uint64_t bench = 0;
  double bench_max_s = 0.0;
};

[[noreturn]] void bad(const std::string& what) {
  throw sim::cli::CommandError{2, what};
}

nlohmann::ordered_json num(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

nlohmann::ordered_json actuators_of(std::uint8_t mask) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < fc::kActuatorCount; ++k) {
    if ((mask >> k) & 1U) a.push_back(fc::kActuatorNames[k]);
  }
  return a;
}

/// Everything the fit concludes from the counts.
struct FitResult {
  TransitionCounts counts;
  FreeMatrixFit free;
  std::vector<RuleFit> rules;  ///< one per family (max order); best = the ML among those covering
  std::size_t best = 0;
  LikelihoodRatioTest test;
};

/// Bootstrap data sets are simulated steps: at most this many in all (about a second).
constexpr double kBootstrapStepBudget = 5e7;
constexpr std::size_t kMinReplicates = 99;

FitResult fit_counts(TransitionCounts counts, const fc::FailureTable& table,
                     const fc::FailureConfig& config, double prior, std::size_t replicates) {
  FitResult r;
  r.counts = counts;
  std::vector<std::uint8_t> masks;
  for (std::size_t i = 0; i < table.size(); ++i) masks.push_back(table.mask(i));
  r.free = fit_free_matrix(r.counts, masks, prior);
  double best_ll = -std::numeric_limits<double>::infinity();
  for (const RuleFamily& f : rule_families(config)) {
    r.rules.push_back(fit_rule_family(r.counts, f));
    const RuleFit& x = r.rules.back();
    if (x.covers && (r.rules.size() == 1 || x.log_likelihood > best_ll)) {
      best_ll = x.log_likelihood;
      r.best = r.rules.size() - 1;
    }
  }
  r.test = likelihood_ratio_test(r.free, r.rules[r.best]);
  // Enough steps per row make the chi-square approximation good; the bootstrap is for few.
  const double budget = kBootstrapStepBudget / std::max(1.0, static_cast<double>(r.counts.steps));
  replicates = std::min<std::size_t>(replicates, static_cast<std::size_t>(budget));
  if (replicates >= kMinReplicates)
    bootstrap_likelihood_ratio_test(r.test, r.counts, r.rules[r.best], masks, replicates);
  return r;
}

/// The steps the fit needs: at least one from ground and one from a failed state.
void check_enough(const TransitionCounts& c, std::size_t files) {
  const std::uint64_t from_failed = c.steps - c.from_ground;
  if (c.from_ground == 0 || from_failed == 0) {
    bad(
        fmt::format("too few transitions to fit: {} steps ({} from ground, {} from a failed state) "
                    "in {} segments of {} files; the fit needs at least one step from ground and "
                    "one from a failed state",
                    c.steps, c.from_ground, from_failed, c.segments, files));
  }
}

std::string interval_text(const FitInterval& i) {
  return fmt::format("[{:.6f}, {:.6f}]", i.lo, i.hi);
}

std::string table_json(const FitResult& r, std::size_t files) {
  nlohmann::ordered_json j;
  j["comment"] = fmt::format(
      "fitted by fwsim failure fit from {} files ({} steps): the free matrix's posterior means, "
      "Dirichlet prior {:g} per row",
      files, r.counts.steps, r.free.prior);
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  for (const std::uint8_t m : r.free.masks) states.push_back(actuators_of(m));
  j["states"] = states;
  j["matrix"] = r.free.mean;
  return j.dump(1) + "\n";
}

/// Probabilities in ppm (the flight code's scale) as the design writes them; LB + GS <= 1.
std::pair<double, double> ppm_pair(double lp, double gp) {
  const double l = std::round(lp * 1e6);
  const double g = std::min(std::round(gp * 1e6), 1e6 - l);
  return {l / 1e6, g / 1e6};
}

std::string design_toml(const FitResult& r, const FailureModel& model, std::size_t files) {
  const RuleFit& b = r.rules[r.best];
  const auto [lp, gp] = ppm_pair(b.p_loop, b.p_ground);
  std::string params = fmt::format("FW_AF_LB_PROB = {}, FW_AF_GS_PROB = {}, FW_AF_TRANS_FREQ = {}",
                                   lp, gp, model.store.get("FW_AF_TRANS_FREQ"));
  params += b.family.max_order > 0 ? fmt::format(", FW_AF_MAX_ORDER = {}", b.family.max_order)
                                   : std::string(", FW_AF_TABLE = 1");
  const std::string which =
      model.profile == "custom" ? "failure = true" : fmt::format("profile = \"{}\"", model.profile);
  return fmt::format(
      "# Fitted by `fwsim failure fit` from {} files ({} steps): the rule family ({}).\n"
      "# p_loop {:.6f} {}, p_ground {:.6f} {} (95% likelihood-ratio intervals);\n"
      "# likelihood-ratio test against the free matrix: statistic {:.3f}, df {:g}, p = {:.4g}.\n"
      "# Fly it: fwsim experiment --design THIS_FILE\n\n"
      "[[condition]]\nname = \"clean\"\n\n"
      "[[condition]]\nname = \"fitted\"\n{}\nparams = {{ {} }}\n",
      files, r.counts.steps, b.family.name, b.p_loop, interval_text(b.p_loop_ci), b.p_ground,
      interval_text(b.p_ground_ci), r.test.statistic, r.test.df, r.test.p(), which, params);
}

nlohmann::ordered_json result_json(const FitResult& r, const FailureModel& model,
                                   const std::vector<std::string>& files, double step_s) {
  nlohmann::ordered_json j;
  j["files"] = files;
  j["step_period_s"] = step_s;
  const TransitionCounts& c = r.counts;
  j["segments"] = c.segments;
  j["observations"] = c.observations;
  j["cells"] = c.cells;
  j["steps"] = c.steps;
  j["collapsed_changes"] = c.collapsed;
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  nlohmann::ordered_json never = nlohmann::ordered_json::array();
  const FreeMatrixFit& f = r.free;
  for (std::size_t i = 0; i < f.masks.size(); ++i) {
    const bool seen = ((c.observed_masks >> f.masks[i]) & 1U) != 0;
    states.push_back({{"index", i},
                      {"name", mask_name(f.masks[i])},
                      {"actuators", actuators_of(f.masks[i])},
                      {"observed", seen},
                      {"steps_from", f.row_total[i]}});
    if (!seen) never.push_back(mask_name(f.masks[i]));
  }
  j["states"] = states;
  j["never_observed"] = never;
  j["counts"] = f.n;
  nlohmann::ordered_json fm;
  fm["prior"] = f.prior;
  fm["level"] = f.level;
  fm["log_likelihood"] = f.log_likelihood;
  fm["parameters"] = f.parameters;
  nlohmann::ordered_json ml = nlohmann::ordered_json::array(), lo = ml, hi = ml;
  for (std::size_t i = 0; i < f.masks.size(); ++i) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array(), b = a, d = a;
    for (std::size_t k = 0; k < f.masks.size(); ++k) {
      a.push_back(num(f.ml[i][k]));
      b.push_back(f.interval[i][k].lo);
      d.push_back(f.interval[i][k].hi);
    }
    ml.push_back(a);
    lo.push_back(b);
    hi.push_back(d);
  }
  fm["ml"] = ml;
  fm["mean"] = f.mean;
  fm["lower"] = lo;
  fm["upper"] = hi;
  j["free_matrix"] = fm;
  nlohmann::ordered_json rules = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.rules.size(); ++k) {
    const RuleFit& x = r.rules[k];
    rules.push_back({{"family", x.family.name},
                     {"max_order", x.family.max_order},
                     {"states", x.family.masks.size()},
                     {"covers", x.covers},
                     {"best", k == r.best},
                     {"log_likelihood", num(x.log_likelihood)},
                     {"p_loop", x.p_loop},
                     {"p_loop_ci", {x.p_loop_ci.lo, x.p_loop_ci.hi}},
                     {"p_loop_identified", x.p_loop_identified},
                     {"p_ground", x.p_ground},
                     {"p_ground_ci", {x.p_ground_ci.lo, x.p_ground_ci.hi}},
                     {"p_ground_identified", x.p_ground_identified},
                     {"stays", x.stays},
                     {"rest_moves", x.rest_moves},
                     {"ground_moves", x.ground_moves},
                     {"other_moves", x.other_moves},
                     {"impossible_steps", x.impossible}});
  }
  j["rule_family"] = rules;
  j["likelihood_ratio_test"] = {
      {"statistic", num(r.test.statistic)},
      {"df", r.test.df},
      {"chi_square_p_value", r.test.p_value},
      {"bootstrap_replicates", r.test.replicates},
      {"bootstrap_p_value", num(r.test.replicates > 0 ? r.test.bootstrap_p_value
                                                      : std::numeric_limits<double>::quiet_NaN())},
      {"p_value", r.test.p()},
      {"possible", r.test.possible}};
  j["profile"] = model.profile;
  return j;
}

void print_rule_fit(const RuleFit& b, const TransitionCounts& c,
                    const std::vector<ObservedSegment>& segs) {
  fmt::print(
      "  counts: stays {}, other steps of rows without p_ground {}, to ground {}, to a "
      "neighbour {}\n",
      b.stays, b.rest_moves, b.ground_moves, b.other_moves);
  fmt::print("  p_loop   {:.6f}  {}\n", b.p_loop,
             b.p_loop_identified ? interval_text(b.p_loop_ci) : "not identified");
  fmt::print("  p_ground {:.6f}  {}\n", b.p_ground,
             b.p_ground_identified
                 ? interval_text(b.p_ground_ci)
                 : "not identified (no step from a failed state with neighbours)");
  if (b.impossible > 0) {
    const TransitionSite& s = c.first[b.impossible_from][b.impossible_to];
    fmt::print("  {} steps the rules cannot make, first {} -> {} at {}\n", b.impossible,
               mask_name(b.impossible_from), mask_name(b.impossible_to),
               where_text(segs[s.segment], s.where));
  }
}

void print_test(const LikelihoodRatioTest& t) {
  fmt::print(
      "\nLikelihood-ratio test, rule family against the free matrix: statistic {:.3f}, df "
      "{:g}, chi-square p = {:.4g}",
      t.statistic, t.df, t.p_value);
  if (t.replicates > 0) {
    fmt::print(", parametric bootstrap p = {:.4g} ({} data sets simulated from the fitted rules)",
               t.bootstrap_p_value, t.replicates);
  }
  fmt::print(": ");
  if (!t.possible && std::isfinite(t.statistic)) {
    fmt::print("no degrees of freedom (the data cannot tell the two apart)\n");
  } else if (t.p() < 0.05) {
    fmt::print("the rules do not explain the data (p < 0.05)\n");
  } else {
    fmt::print("the rules explain the data (p >= 0.05)\n");
  }
}

void print_report(const FitResult& r, const std::vector<ObservedSegment>& segs,
                  const std::vector<std::string>& files, double step_s) {
  const TransitionCounts& c = r.counts;
  const FreeMatrixFit& f = r.free;
  fmt::print("Failure chain fit: {} files, {} segments, {} observations\n", files.size(),
             c.segments, c.observations);
  fmt::print("Step grid: every {:g} s; {} cells, {} steps ({} from ground)\n", step_s, c.cells,
             c.steps, c.from_ground);
  if (c.collapsed > 0) {
    fmt::print(
        "Note: {} state changes fell in a cell that already changed and were merged into "
        "its last state (observations finer than the step grid)\n",
        c.collapsed);
  }
  fmt::print("\nStates ({} valid):\n{:>3}  {:<16} {:>10}\n", f.masks.size(), "#", "state",
             "steps out");
  std::string never;
  for (std::size_t i = 0; i < f.masks.size(); ++i) {
    const bool seen = ((c.observed_masks >> f.masks[i]) & 1U) != 0;
    if (!seen) never += (never.empty() ? "" : ", ") + mask_name(f.masks[i]);
    fmt::print("{:>3}  {:<16} {:>10}{}\n", i, mask_name(f.masks[i]), f.row_total[i],
               seen ? "" : "  (never observed)");
  }
  fmt::print("States never observed: {}\n", never.empty() ? "none" : never);

  fmt::print(
      "\nRule family (p_loop, p_ground; state set from the max order and the forbidden "
      "pairs), maximum likelihood, 95% likelihood-ratio intervals:\n");
  for (std::size_t k = 0; k < r.rules.size(); ++k) {
    const RuleFit& x = r.rules[k];
    if (!x.covers) {
      fmt::print("  {:<20} cannot hold the observed states\n", x.family.name);
      continue;
    }
    fmt::print("  {:<20} log-likelihood {:.3f}{}\n", x.family.name, x.log_likelihood,
               k == r.best ? "  <- best" : "");
  }
  const RuleFit& b = r.rules[r.best];
  if (!b.covers) {
    fmt::print(
        "  no rule family holds the observed states (a --table file's states): the free "
        "matrix only\n");
  } else {
    print_rule_fit(b, c, segs);
  }
  print_test(r.test);
  fmt::print(
      "\nFree matrix (Dirichlet prior {:g} per row), observed steps: from -> to: count, "
      "ML, 95% credible interval\n",
      f.prior);
  for (std::size_t i = 0; i < f.masks.size(); ++i) {
    for (std::size_t k = 0; k < f.masks.size(); ++k) {
      if (f.n[i][k] == 0) continue;
      fmt::print("  {:<16} -> {:<16} {:>9}  {:.6f}  {}\n", mask_name(f.masks[i]),
                 mask_name(f.masks[k]), f.n[i][k], f.ml[i][k], interval_text(f.interval[i][k]));
    }
  }
}

void run_bench(const FitOptions& o, const FailureModel& model) {
  const std::uint64_t n = o.bench;
  const std::uint32_t period = model.config.step_period_us;
  // A timeline CSV of n sampled steps (every step an entry), as a recorded run writes it.
  fc::FailureChain chain(model.table);
  chain.configure(model.config.seed, period);
  chain.restart();
  std::vector<fc::FailureTimelineEntry> entries;
  entries.reserve(n);
  for (std::uint64_t k = 1; k <= n; ++k) entries.push_back({k * period, chain.step()});
  std::ostringstream text;
  write_timeline_csv(text, entries);
  const std::string csv = text.str();
  entries.clear();
  entries.shrink_to_fit();

  // CPU time of this one thread (the machine may be shared: wall time is printed beside it).
  const FitInputModel in{&model.table, model.config, model.store.get("FW_AF_TRANS_FREQ"), {}, 0};
  const auto cpu = [] { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu();
  const std::vector<ObservedSegment> segs = parse_fit_input(csv, "bench.csv", in);
  const double c1 = cpu();
  const FitResult r =
      fit_counts(count_transitions(segs, period), model.table, model.config, o.prior, o.bootstrap);
  const double c2 = cpu();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const double parse_s = c1 - c0;
  const double fit_s = c2 - c1;
  const RuleFit& b = r.rules[r.best];
  fmt::print(
      "bench: {} observed steps ({:.1f} MB of timeline CSV); CPU time on one core: parse "
      "{:.3f} s, count and fit {:.3f} s ({} bootstrap data sets), total {:.3f} s (wall {:.3f} s)\n",
      r.counts.steps, static_cast<double>(csv.size()) / 1e6, parse_s, fit_s, r.test.replicates,
      parse_s + fit_s, wall_s);
  fmt::print("bench: p_loop {:.6f} {}, p_ground {:.6f} {}\n", b.p_loop, interval_text(b.p_loop_ci),
             b.p_ground, interval_text(b.p_ground_ci));
  if (o.bench_max_s > 0.0) {
    const bool ok = parse_s + fit_s <= o.bench_max_s;
    fmt::print("bench: limit {:g} s: {}\n", o.bench_max_s, ok ? "ok" : "FAILED");
    if (!ok) throw sim::cli::CommandError{1, "failure fit bench: slower than the limit"};
  }
}

void run_fit(const FitOptions& o) {
  const FailureModel model = resolve_failure_model(o.model);
  if (!(o.prior > 0.0) || !std::isfinite(o.prior))
    bad(fmt::format("--prior {}: must be > 0", o.prior));
  if (o.bench > 0) {
    run_bench(o, model);
    return;
  }
  if (o.files.empty()) bad("no input files (fwsim failure fit FILE...)");
  const std::uint32_t period = model.config.step_period_us;
  const double step_s = static_cast<double>(period) * 1e-6;
  if (!(o.max_gap_s >= 0.0 && o.max_gap_s <= 1e6))
    bad(fmt::format("--max-gap {}: must be in [0, 1e6] s (0: off)", o.max_gap_s));
  FitInputModel in{&model.table, model.config, model.store.get("FW_AF_TRANS_FREQ"),
                   o.model.table_file, static_cast<std::uint64_t>(std::llround(o.max_gap_s * 1e6))};
  std::vector<ObservedSegment> segs;
  for (const std::string& path : o.files) {
    try {
      std::vector<ObservedSegment> s = read_fit_input(path, in);
      for (auto& x : s) segs.push_back(std::move(x));
    } catch (const FailureInputError& e) {
      bad(e.what());
    }
  }
  const TransitionCounts counts = count_transitions(segs, period);
  check_enough(counts, o.files.size());
  const FitResult r = fit_counts(counts, model.table, model.config, o.prior, o.bootstrap);

  // Every output is made, and the table read back as `--table` reads it, before any is written.
  std::string table_text, design_text;
  if (!o.table_out.empty()) {
    for (const std::uint8_t m : r.free.masks) {
      if (fc::is_forbidden(m))
        bad(
            fmt::format("--table-out: state {} holds a forbidden pair, which a table file cannot "
                        "hold (the 2023 table's states)",
                        mask_name(m)));
    }
    table_text = table_json(r, o.files.size());
    try {
      (void)parse_failure_table(table_text, o.table_out);
    } catch (const FailureInputError& e) {
      throw std::logic_error(fmt::format("the fitted table does not read back: {}", e.what()));
    }
  }
  if (!o.design_out.empty()) {
    if (!r.rules[r.best].covers)
      bad("--design-out: no rule family holds the observed states (they are a --table file's)");
    design_text = design_toml(r, model, o.files.size());
  }
  for (const auto& w : model.warnings) fmt::print(stderr, "fwsim failure fit: warning: {}\n", w);
  if (o.json) {
    fmt::print("{}\n", result_json(r, model, o.files, step_s).dump(2));
  } else {
    print_report(r, segs, o.files, step_s);
  }
  if (!o.table_out.empty()) io::write_file_atomically(o.table_out, table_text);
  if (!o.design_out.empty()) io::write_file_atomically(o.design_out, design_text);
}

}  // namespace

CLI::App* add_fit_command(CLI::App& failure) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* fit = failure.add_subcommand(
      "fit", "Learn the failure chain from ULogs, timeline CSVs or labelled CSVs");
  fit->add_option("files", o->files, "ULog (.ulg), timeline CSV or labelled CSV files");
  fit->add_option("--failure-profile", o->model.profile,
                  "Failure profile the logs were flown with (its step rate, table, max order)");
  fit->add_option("--param", o->model.params, "NAME=VALUE, a FW_AF_* parameter (repeatable)")
      ->allow_extra_args(false);
  fit->add_option("--table", o->model.table_file,
                  "The valid states (and timeline indices) from a table file instead of the rules");
  fit->add_flag("--allow-unreachable", o->model.allow_unreachable,
                "Accept a --table with states unreachable from ground");
  fit->add_option(
         "--prior", o->prior,
         "Dirichlet prior of the free matrix: total strength per row, split over its entries (> 0)")
      ->capture_default_str();
  fit->add_option("--max-gap", o->max_gap_s,
                  "ULog: a silence longer than this splits a log, s, for a recorder that logs "
                  "every step (default 0, off: the experiment logs failure_state on change)");
  fit->add_option(
         "--bootstrap", o->bootstrap,
         "Parametric bootstrap data sets of the likelihood-ratio test (0: chi-square only; "
         "fewer when they would exceed 5e7 simulated steps, none below 99)")
      ->capture_default_str();
  fit->add_option("--table-out", o->table_out,
                  "Write the free matrix as a table file (fwsim failure --table)");
  fit->add_option("--design-out", o->design_out,
                  "Write the fitted rules as an experiment design (fwsim experiment --design)");
  fit->add_flag("--json", o->json, "Print JSON instead of text");
  fit->add_option("--bench", o->bench,
                  "Benchmark: fit N steps sampled from the configured chain (no files)");
  fit->add_option(
      "--bench-max-s", o->bench_max_s,
      "With --bench: fail (status 1) when parse + fit take more CPU time, s (0: no limit)");
  fit->callback([o] { run_fit(*o); });
  return fit;
}

}  // namespace sim::failure_cli
