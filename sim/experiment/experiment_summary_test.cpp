// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_summary.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <limits>

#include <fmt/core.h>
#include <cmath>
#include <fstream>

#include "sim/experiment/ensemble_runner.hpp"

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
namespace ex = sim::experiment;
namespace fs = std::filesystem;

namespace {

// Condition names of the default design.
namespace C {
const std::string Clean = "clean";
const std::string Failure = "failure";
}  // namespace C

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("fwsim_summary_test_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

ex::ExperimentDesign two_seed_pid() {
  ex::ExperimentDesign d = ex::default_design(true);
  d.controllers = ex::builtin_controllers({"pid"});
  d.seed_count = 3;
  return d;
}

void put(const fs::path& dir, ex::FlightResult r,
         const std::vector<std::pair<double, double>>& track) {
  ex::write_file_atomically(dir / (r.id + ".json"), ex::to_json(r).dump());
  std::string csv = "t_s,north_m,east_m,alt_m,failure_mask\n";
  double t = 0.0;
  for (const auto& [n, e] : track)
    csv += std::to_string(t += 0.5) + "," + std::to_string(n) + "," + std::to_string(e) + ",50,0\n";
  ex::write_file_atomically(dir / (r.id + ".csv"), csv);
}

ex::FlightResult result(const std::string& id, const std::string& c, std::uint64_t seed,
                        ex::FlightOutcome o, double dtw, double norm) {
  ex::FlightResult r;
  r.id = id;
  r.controller = "pid";
  r.condition = c;
  r.seed = seed;
  r.outcome = o;
  r.dtw_m = dtw;
  r.dtw_norm_m = norm;
  r.duration_s = 100.0;
  return r;
}

}  // namespace

TEST(ExperimentSummary, StatisticsCountsAndBaseline) {
  TempDir tmp;
  const ex::ExperimentDesign d = two_seed_pid();
  using O = ex::FlightOutcome;
  // Clean tracks: straight lines east of each other by 0, 10 and 30 m (3 points each).
  put(tmp.path, result("pid_clean_s1", C::Clean, 1, O::Completed, 100.0, 1.0),
      {{0, 0}, {10, 0}, {20, 0}});
  put(tmp.path, result("pid_clean_s2", C::Clean, 2, O::Completed, 200.0, 2.0),
      {{0, 10}, {10, 10}, {20, 10}});
  put(tmp.path, result("pid_clean_s3", C::Clean, 3, O::Completed, 600.0, 6.0),
      {{0, 30}, {10, 30}, {20, 30}});
  ex::FlightResult crash = result("pid_failure_s1", C::Failure, 1, O::Crash, kNaN, kNaN);
  crash.crash_time_s = 42.0;
  put(tmp.path, crash, {{0, 0}});
  put(tmp.path, result("pid_failure_s2", C::Failure, 2, O::Completed, 500.0, 5.0), {{0, 0}});
  // pid_failure_s3 is missing.

  const ex::ExperimentSummary s = ex::summarize_experiment(d, tmp.path);
  ASSERT_EQ(s.configurations.size(), 2U);
  const ex::ConfigSummary& clean = s.configurations[0];
  EXPECT_EQ(clean.n, 3U);
  EXPECT_EQ(clean.completed, 3U);
  EXPECT_DOUBLE_EQ(clean.dtw_m.mean, 300.0);  // (100 + 200 + 600) / 3
  // sd: deviations -200, -100, 300 -> (40000 + 10000 + 90000) / 2 = 70000
  EXPECT_NEAR(clean.dtw_m.sd, std::sqrt(70000.0), 1e-9);
  EXPECT_DOUBLE_EQ(clean.dtw_m.median, 200.0);
  EXPECT_DOUBLE_EQ(clean.dtw_norm_m.mean, 3.0);
  const ex::ConfigSummary& fail = s.configurations[1];
  EXPECT_EQ(fail.n, 2U);
  EXPECT_EQ(fail.crashes, 1U);
  EXPECT_EQ(fail.completed, 1U);
  EXPECT_DOUBLE_EQ(fail.dtw_m.mean, 500.0);
  ASSERT_EQ(s.missing.size(), 1U);
  EXPECT_EQ(s.missing[0], "pid_failure_s3");

  // Baseline: pairs (1,2) 10 m apart, (1,3) 30 m, (2,3) 20 m; equal-length parallel lines match
  // diagonally: DTW = 3 x offset, |pi| = 3, so DTW/|pi| = the offset.
  ASSERT_EQ(s.baselines.size(), 1U);
  EXPECT_EQ(s.baselines[0].pairs, 3U);
  EXPECT_NEAR(s.baselines[0].dtw_m.mean, (30.0 + 90.0 + 60.0) / 3.0, 1e-6);
  EXPECT_NEAR(s.baselines[0].dtw_norm_m.mean, 20.0, 1e-6);

  const std::string csv = ex::summary_csv(s);
  EXPECT_NE(csv.find("pid,failure,2,1,1,0,500,"), std::string::npos) << csv;
  const nlohmann::json j = ex::to_json(s);
  EXPECT_EQ(j.at("flights").size(), 5U);
  EXPECT_TRUE(j.at("flights").at(1).at("dtw_m").is_null());
  EXPECT_EQ(j.at("flights").at(1).at("crash_time_s").get<double>(), 42.0);
}

TEST(ExperimentSummary, FlagsDifferentFailureTimelinesForOneSeed) {
  TempDir tmp;
  ex::ExperimentDesign d = ex::default_design(true);
  d.controllers = ex::builtin_controllers({"pid", "rcac1"});
  d.seed_count = 1;
  using O = ex::FlightOutcome;
  ex::FlightResult a = result("pid_failure_s1", C::Failure, 1, O::Completed, 1.0, 1.0);
  a.timeline = {{41.0, 2, 2}, {42.0, 0, 0}, {80.0, 1, 1}};
  ex::FlightResult b = result("rcac1_failure_s1", C::Failure, 1, O::Crash, kNaN, kNaN);
  b.controller = "rcac1";
  b.duration_s = 60.0;  // crashed before the third event: the common part agrees
  b.timeline = {{41.0, 2, 2}, {42.0, 0, 0}};
  put(tmp.path, a, {{0, 0}});
  put(tmp.path, b, {{0, 0}});
  EXPECT_TRUE(ex::summarize_experiment(d, tmp.path).timeline_mismatches.empty());
  b.timeline[1].mask = 4;
  put(tmp.path, b, {{0, 0}});
  EXPECT_EQ(ex::summarize_experiment(d, tmp.path).timeline_mismatches.size(), 2U);
  // Same actuators, another sensor failed (the joint chain's components beyond the mask).
  b.timeline[1].mask = 0;
  b.timeline[1].components = 1024;
  put(tmp.path, b, {{0, 0}});
  EXPECT_EQ(ex::summarize_experiment(d, tmp.path).timeline_mismatches.size(), 2U);
}

TEST(FlightResult, JsonRoundTripKeepsNoValueAsNull) {
  ex::FlightResult r = result("pid_clean_s1", C::Clean, 1, ex::FlightOutcome::Crash, kNaN, kNaN);
  r.crash_time_s = 12.5;
  r.timeline = {{1.0, 3, 4}};
  const nlohmann::json j = ex::to_json(r);
  EXPECT_TRUE(j.at("dtw_m").is_null());
  const ex::FlightResult back = ex::result_from_json(j);
  EXPECT_EQ(back.outcome, ex::FlightOutcome::Crash);
  EXPECT_TRUE(std::isnan(back.dtw_m));
  EXPECT_EQ(back.crash_time_s, 12.5);
  ASSERT_EQ(back.timeline.size(), 1U);
  EXPECT_EQ(back.timeline[0].mask, 4);
  nlohmann::json bad = j;
  bad["outcome"] = "exploded";
  EXPECT_THROW(ex::result_from_json(bad), std::invalid_argument);
}

TEST(FlightResult, AtomicWriteLeavesNoTemporary) {
  TempDir tmp;
  ex::write_file_atomically(tmp.path / "a.json", "{}");
  ex::write_file_atomically(tmp.path / "a.json", "{\"x\":1}");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path)) ++files;
  EXPECT_EQ(files, 1U);
  std::ifstream f(tmp.path / "a.json");
  std::string text((std::istreambuf_iterator<char>(f)), {});
  EXPECT_EQ(text, "{\"x\":1}");
  EXPECT_THROW(ex::write_file_atomically(tmp.path / "no" / "such" / "dir.json", "{}"),
               std::runtime_error);
}

TEST(ExperimentSummary, PairedDifferencesRankingAndCrashes) {
  TempDir tmp;
  ex::ExperimentDesign d = ex::default_design(true);
  d.controllers = ex::builtin_controllers({"pid", "rcac1"});
  d.seed_count = 5;
  using O = ex::FlightOutcome;
  // pid: clean DTW 100 s, failure 100 s + 10 s (s = 1..5): failure - clean = 10, 20, 30, 40, 50,
  // all positive: exact Wilcoxon p = 2 / 2^5 = 0.0625 (not significant at 5% with 5 pairs).
  // rcac1: clean 100 s + 5; in failure seed 2 crashes at 300 s in state 4 with AIL_L + ELE failed.
  for (std::uint64_t s = 1; s <= 5; ++s) {
    const double base = 100.0 * static_cast<double>(s);
    put(tmp.path, result(fmt::format("pid_clean_s{}", s), C::Clean, s, O::Completed, base, 1.0),
        {{0, 0}});
    put(tmp.path,
        result(fmt::format("pid_failure_s{}", s), C::Failure, s, O::Completed, base + 10.0 * s,
               1.0),
        {{0, 0}});
    ex::FlightResult c =
        result(fmt::format("rcac1_clean_s{}", s), C::Clean, s, O::Completed, base + 5.0, 1.0);
    c.controller = "rcac1";
    put(tmp.path, c, {{0, 0}});
    ex::FlightResult f =
        result(fmt::format("rcac1_failure_s{}", s), C::Failure, s, O::Completed, base + 1.0, 1.0);
    f.controller = "rcac1";
    if (s == 2) {
      f.outcome = O::Crash;
      f.dtw_m = kNaN;
      f.crash_time_s = 300.0;
      f.crash_state = 4;
      f.crash_mask = 0b101;
    }
    put(tmp.path, f, {{0, 0}});
  }
  const ex::ExperimentSummary s = ex::summarize_experiment(d, tmp.path);
  auto find = [&](const std::string& kind, const std::string& a) -> const ex::PairedComparison& {
    for (const ex::PairedComparison& p : s.paired) {
      if (p.kind == kind && p.metric == "dtw_m" && p.a == a) return p;
    }
    throw std::runtime_error("no comparison " + a);
  };
  const ex::PairedComparison& pf = find("failure - clean", "pid in failure");
  EXPECT_EQ(pf.b, "pid in clean");
  EXPECT_EQ(pf.differences, (std::vector<double>{10, 20, 30, 40, 50}));
  EXPECT_DOUBLE_EQ(pf.mean, 30.0);
  EXPECT_DOUBLE_EQ(pf.wilcoxon.p_value, 0.0625);
  EXPECT_FALSE(pf.significant);
  EXPECT_GT(pf.ci95.lo, 10.0);
  EXPECT_LT(pf.ci95.hi, 50.0);
  EXPECT_NE(pf.words.find("not significant"), std::string::npos) << pf.words;
  // rcac1 failure - clean: the crashed seed 2 is not paired: 4 pairs of -4.
  const ex::PairedComparison& rf = find("failure - clean", "rcac1 in failure");
  EXPECT_EQ(rf.seeds, (std::vector<std::uint64_t>{1, 3, 4, 5}));
  EXPECT_EQ(rf.differences, (std::vector<double>{-4, -4, -4, -4}));
  // rcac1 - pid in clean: +5 on every seed.
  const ex::PairedComparison& rc = find("controller - reference", "rcac1 in clean");
  EXPECT_EQ(rc.b, "pid in clean");
  EXPECT_DOUBLE_EQ(rc.mean, 5.0);
  // Ranking in failure: pid (0 crashes) before rcac1 (1 crash) although rcac1's median DTW is
  // lower.
  ASSERT_EQ(s.ranking.size(), 2U);
  EXPECT_EQ(s.ranking[1].condition, "failure");
  EXPECT_EQ(s.ranking[1].order[0].controller, "pid");
  EXPECT_EQ(s.ranking[1].order[1].crashes, 1U);
  // In clean, no crash: the lower median DTW first.
  EXPECT_EQ(s.ranking[0].order[0].controller, "pid");
  ASSERT_EQ(s.crashed, (std::vector<std::string>{"rcac1_failure_s2"}));
  const nlohmann::json j = ex::to_json(s);
  ASSERT_EQ(j.at("crashes").size(), 1U);
  EXPECT_EQ(j.at("crashes")[0].at("failed"), "AIL_L+ELE");
  EXPECT_EQ(j.at("crashes")[0].at("failure_state"), 4);
  EXPECT_EQ(j.at("crashes")[0].at("t_s"), 300.0);
  EXPECT_NE(ex::summary_table(s).find(
                "crash: rcac1_failure_s2 at 300.0 s, failure state 4 (failed: AIL_L+ELE)"),
            std::string::npos);
  EXPECT_TRUE(s.switch_never_on.empty());
  // summary.csv says it in words on the configuration's row.
  EXPECT_NE(ex::summary_csv(s).find("\"mean +30.0 m over 5 seeds, 95% CI"), std::string::npos)
      << ex::summary_csv(s);
  EXPECT_NE(ex::summary_csv(s).find("Wilcoxon p = 0.0625, not significant\""), std::string::npos);
}

TEST(ExperimentSummary, WarnsWhenTheMissionEndsBeforeTheSwitch) {
  TempDir tmp;
  ex::ExperimentDesign d = two_seed_pid();
  d.seed_count = 1;
  ex::FlightResult f =
      result("pid_failure_s1", C::Failure, 1, ex::FlightOutcome::Completed, 1.0, 1.0);
  f.duration_s = d.failure_on_s - 1.0;
  put(tmp.path, f, {{0, 0}});
  put(tmp.path, result("pid_clean_s1", C::Clean, 1, ex::FlightOutcome::Completed, 1.0, 1.0),
      {{0, 0}});
  const ex::ExperimentSummary s = ex::summarize_experiment(d, tmp.path);
  EXPECT_EQ(s.switch_never_on, (std::vector<std::string>{"pid_failure_s1"}));
  EXPECT_NE(ex::summary_table(s).find("ended before the failure switch came on"),
            std::string::npos);
}
