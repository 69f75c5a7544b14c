// SPDX-License-Identifier: MIT
#include "sim/experiment/design_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/core.h>

#include "sim/experiment/experiment_design.hpp"

namespace ex = sim::experiment;

namespace {

std::string error_of(const std::string& toml) {
  try {
    ex::parse_design_toml(toml, "d.toml");
  } catch (const ex::DesignFileError& e) {
    return e.what();
  }
  return "(no error)";
}

constexpr const char* kFull = R"(
seeds = 4
first_seed = 7
plan = "rect"
duration_s = 240
failure_on_s = 40.5
reference = "pid"
[environment]
wind_north_m_s = 3
wind_east_m_s = -1.5
turbulence_w20_m_s = 4
[params]
FW_L1_PERIOD = 22
[[controller]]
name = "pid"
[[controller]]
name = "rcac-ru005"
base = "rcac1"
params = { FW_RCAC_RR_RU = 0.05 }
[[condition]]
name = "clean"
[[condition]]
name = "lock"
profile = "lock"
params = { FW_AF_LB_PROB = 0.5, FW_AF_GS_PROB = 0.2 }
[[sweep]]
param = "FW_RR_P"
values = [0.04, 0.06]
controllers = ["rcac-ru005"]
)";

}  // namespace

TEST(DesignFile, ReadsEverySection) {
  const ex::ExperimentDesign d = ex::parse_design_toml(kFull, "d.toml");
  EXPECT_EQ(d.seed_count, 4U);
  EXPECT_EQ(d.first_seed, 7U);
  EXPECT_EQ(d.plan, "rect");
  EXPECT_EQ(d.failure_on_s, 40.5);
  EXPECT_EQ(d.wind_east_m_s, -1.5);
  EXPECT_EQ(d.turbulence_w20_m_s, 4.0);
  ASSERT_EQ(d.controllers.size(), 2U);
  EXPECT_EQ(d.controllers[1].base, "rcac1");
  ASSERT_EQ(d.conditions.size(), 2U);
  EXPECT_FALSE(d.conditions[0].failure);
  EXPECT_TRUE(d.conditions[1].failure);  // a profile turns the failure switch on
  // The sweep makes two configurations of rcac-ru005; pid is left alone: 3 x 2 conditions x 4
  // seeds.
  const auto rc = ex::resolve_controllers(d);
  ASSERT_EQ(rc.size(), 3U);
  EXPECT_EQ(rc[1].name, "rcac-ru005+FW_RR_P=0.04");
  EXPECT_EQ(ex::enumerate_flights(d).size(), 24U);
  EXPECT_EQ(ex::flight_id(d, ex::enumerate_flights(d)[3]), "rcac-ru005+FW_RR_P=0.04_lock_s7");
  // The flight's parameters: common, built-in (RCAC on, every ALF = 1), controller, sweep, profile,
  // condition.
  const ex::ParamList p = ex::flight_params(d, rc[1], 1);
  EXPECT_EQ(p.front(), (std::pair<std::string, double>{"FW_L1_PERIOD", 22.0}));
  EXPECT_EQ(p.back(), (std::pair<std::string, double>{"FW_AF_LB_PROB", 0.5}));
}

TEST(DesignFile, RoundTripThroughPrintDesign) {
  const ex::ExperimentDesign d = ex::parse_design_toml(kFull, "d.toml");
  const std::string text = ex::design_toml(d);
  const ex::ExperimentDesign back = ex::parse_design_toml(text, "printed.toml");
  EXPECT_EQ(ex::design_difference(d, back), "") << text;
  EXPECT_EQ(ex::design_toml(back), text);
  // The default design too.
  const ex::ExperimentDesign def = ex::default_design(false);
  EXPECT_EQ(ex::design_difference(def, ex::parse_design_toml(ex::design_toml(def), "x")), "");
  // An empty file is the default design.
  EXPECT_EQ(ex::design_difference(def, ex::parse_design_toml("", "empty.toml")), "");
}

TEST(DesignFile, ClearErrors) {
  EXPECT_EQ(error_of("seed = 3\n"),
            "d.toml: seed: unknown key (known here: seeds, first_seed, plan, duration_s, "
            "failure_on_s, track_rate_hz, "
            "ulog_rate_hz, reference, environment, params, controller, condition, sweep)");
  EXPECT_EQ(error_of("[environment]\nwind = 3\n"),
            "d.toml: environment.wind: unknown key (known here: wind_north_m_s, wind_east_m_s, "
            "turbulence_w20_m_s)");
  EXPECT_EQ(error_of("seeds = \"twelve\"\n"), "d.toml: seeds: expected an integer");
  EXPECT_EQ(error_of("seeds = 0\n"), "d.toml: seeds: 0 out of range [1, 10000]");
  EXPECT_EQ(error_of("duration_s = \"long\"\n"), "d.toml: duration_s: expected a number");
  EXPECT_EQ(error_of("[environment]\nturbulence_w20_m_s = 1e6\n"),
            "d.toml: turbulence: 1000000 m/s: W20 must be in [0, 23] m/s (severe)");
  EXPECT_EQ(error_of("[[controller]]\nname = \"lqr\"\n"),
            "d.toml: controllers: unknown controller 'lqr' (pid, or rcac<alpha> with 0 < alpha <= "
            "1, e.g. rcac0.5; or "
            "give a named controller a base)");
  EXPECT_EQ(error_of("[[controller]]\nname = \"x\"\nbase = \"lqr\"\n"),
            "d.toml: controller 'x': unknown base 'lqr' (pid, or rcac<alpha> with 0 < alpha <= 1)");
  EXPECT_EQ(error_of("[[condition]]\nname = \"f\"\nprofile = \"melt\"\n"),
            "d.toml: condition 'f': unknown failure profile 'melt' (known: physical, lock, "
            "paper2023, joint, drift)");
  EXPECT_EQ(error_of("[[sweep]]\nparam = \"FW_RR_P\"\nvalues = []\n"),
            "d.toml: sweep[0].values: empty: a sweep needs at least one value");
  EXPECT_EQ(error_of("[[sweep]]\nparam = \"FW_RR_P\"\nvalues = [9]\n"),
            "d.toml: sweep: FW_RR_P = 9: 9 out of range [0.005, 1] %/rad/s");
  EXPECT_EQ(error_of("[params]\nFW_NOPE = 1\n"),
            "d.toml: param: FW_NOPE = 1: unknown parameter (see `fwsim params`)");
  EXPECT_EQ(error_of("[params]\nFW_AF_SEED = 1\n"),
            "d.toml: param: FW_AF_SEED is derived from each flight's seed (set the seeds instead)");
  // Each value in range, the pair not: the flight application's own check, named with the
  // configuration.
  EXPECT_NE(error_of("[[condition]]\nname = \"f\"\nfailure = true\nparams = { FW_AF_LB_PROB = 0.7, "
                     "FW_AF_GS_PROB = 0.5 }\n")
                .find("controller 'pid' in condition 'f': parameter FW_AF_GS_PROB: "),
            std::string::npos);
  EXPECT_EQ(error_of("controller = []\n"),
            "d.toml: controller: empty (leave it out for the default controllers)");
  EXPECT_EQ(error_of("[[controller]]\nbase = \"pid\"\n"), "d.toml: controller[0]: no name");
  EXPECT_EQ(error_of("[[controller]]\nname = \"a_b\"\nbase = \"pid\"\n"),
            "d.toml: controller 'a_b': a name is letters, digits, '.' and '-' (it names files)");
  EXPECT_EQ(error_of("seeds = 1\nplan = [\n").substr(0, 32),
            "d.toml: not valid TOML: line 2, ");  // syntax: file, line, column
  EXPECT_EQ(error_of("reference = \"lqr\"\n"),
            "d.toml: reference: 'lqr' is not one of the configurations");
}

TEST(DesignFile, UnreadableFileIsNamed) {
  try {
    ex::read_design_file("/nonexistent/design.toml");
    FAIL();
  } catch (const ex::DesignFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/design.toml: no such file");
  }
  try {
    ex::read_design_file("/tmp");
    FAIL();
  } catch (const ex::DesignFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp: is a directory, not a file");
  }
}

TEST(DesignFile, ConditionFailureTableIsResolvedAgainstTheDesignAndChecked) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "design_file_failure_table";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "tables");
  const auto write = [](const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
  };
  write(dir / "tables" / "good.json",
        R"({"states": [[], ["RUD"]], "matrix": [[0.5, 0.5], [0.5, 0.5]]})");
  write(dir / "tables" / "bad.json",
        R"({"states": [[], ["AIL_X"]], "matrix": [[0.5, 0.5], [0.5, 0.5]]})");
  const auto design = [](const std::string& table, bool failure = true) {
    return fmt::format("[[condition]]\nname = \"fitted\"\nfailure = {}\nfailure_table = \"{}\"\n",
                       failure, table);
  };
  write(dir / "good.toml", design("tables/good.json"));
  const ex::ExperimentDesign d = ex::read_design_file(dir / "good.toml");
  ASSERT_EQ(d.conditions.size(), 1U);
  EXPECT_EQ(d.conditions[0].failure_table, (dir / "tables" / "good.json").string());
  // The printed design names the resolved file and reads back to the same design.
  write(dir / "printed.toml", ex::design_toml(d));
  EXPECT_EQ(ex::read_design_file(dir / "printed.toml").conditions, d.conditions);
  // ... and so does the stored form (experiment.json).
  EXPECT_EQ(ex::design_from_json(ex::to_json(d)).conditions, d.conditions);

  const auto error = [&](const std::string& name, const std::string& text) {
    write(dir / name, text);
    try {
      ex::read_design_file(dir / name);
    } catch (const ex::DesignFileError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  const std::string f = (dir / "f.toml").string();
  EXPECT_EQ(error("f.toml", design("tables/none.json")),
            f + ": condition[0].failure_table: " + (dir / "tables" / "none.json").string() +
                ": no such file");
  EXPECT_EQ(error("f.toml", design("tables/bad.json")),
            f + ": condition[0].failure_table: " + (dir / "tables" / "bad.json").string() +
                ": state 1: unknown actuator \"AIL_X\" (known: AIL_L, AIL_R, ELE, THR, RUD)");
  EXPECT_EQ(error("f.toml", design("")),
            f + ": condition[0].failure_table: empty (leave it out for FW_AF_TABLE's table)");
  EXPECT_EQ(error("f.toml", design("tables/good.json", false)),
            f + ": condition 'fitted': a failure table needs the failure switch (failure = true)");
  std::filesystem::remove_all(dir);
}
