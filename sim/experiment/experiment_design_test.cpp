// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_design.hpp"

#include <gtest/gtest.h>

#include <set>

#include "sim/experiment/controller_spec.hpp"
#include "sim/experiment/experiment_plan.hpp"

namespace ex = sim::experiment;

TEST(ControllerSpec, PidTurnsRcacOff) {
  const auto c = ex::controller_by_name("pid");
  ASSERT_TRUE(c);
  ASSERT_EQ(c->params.size(), 1U);
  EXPECT_EQ(c->params[0].first, "FW_RCAC_EN");
  EXPECT_EQ(c->params[0].second, 0.0F);
}

TEST(ControllerSpec, RcacSetsEveryChannelsAlpha) {
  const auto c = ex::controller_by_name("rcac0.5");
  ASSERT_TRUE(c);
  std::set<std::string> alf;
  for (const auto& [name, value] : c->params) {
    if (name == "FW_RCAC_EN") {
      EXPECT_EQ(value, 1.0F);
    } else {
      EXPECT_EQ(value, 0.5F) << name;
      alf.insert(name);
    }
  }
  EXPECT_EQ(alf, (std::set<std::string>{"FW_RCAC_PR_ALF", "FW_RCAC_RR_ALF", "FW_RCAC_YR_ALF"}));
}

TEST(ControllerSpec, RejectsUnknownAndOutOfRange) {
  for (const char* bad : {"", "lqr", "rcac", "rcac0", "rcac1.5", "rcac-1", "rcac0.5x", "PID"}) {
    EXPECT_FALSE(ex::controller_by_name(bad)) << bad;
  }
}

TEST(ExperimentDesign, EnumeratesEveryConfigurationSeedMajor) {
  ex::ExperimentDesign d = ex::default_design(false);
  d.seed_count = 4;
  d.first_seed = 10;
  const auto flights = ex::enumerate_flights(d);
  ASSERT_EQ(flights.size(), 3U * 2U * 4U);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < flights.size(); ++i) {
    EXPECT_EQ(flights[i].index, i);
    ids.insert(ex::flight_id(d, flights[i]));
  }
  EXPECT_EQ(ids.size(), flights.size());
  // The first six are seed 10: every controller clean and failure.
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(flights[i].seed, 10U);
  EXPECT_EQ(flights[6].seed, 11U);
  EXPECT_EQ(ex::flight_id(d, flights[3]), "rcac0.5_failure_s10");
}

TEST(ExperimentDesign, ShardsPartitionTheFlights) {
  ex::ExperimentDesign d = ex::default_design(false);
  d.seed_count = 5;
  const auto flights = ex::enumerate_flights(d);
  std::vector<int> hits(flights.size(), 0);
  for (std::size_t k = 0; k < 4; ++k) {
    const ex::Shard s{k, 4};
    for (const auto& f : flights) hits[f.index] += s.contains(f) ? 1 : 0;
  }
  for (const int h : hits) EXPECT_EQ(h, 1);
}

TEST(ExperimentDesign, ParsesShardSpecs) {
  const auto s = ex::parse_shard("2/5");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->k, 2U);
  EXPECT_EQ(s->n, 5U);
  EXPECT_TRUE(ex::parse_shard("0/1"));
  for (const char* bad :
       {"", "3", "5/5", "6/5", "1/0", "/4", "1/", "a/4", "1/4x", "-1/4", "1//4"}) {
    EXPECT_FALSE(ex::parse_shard(bad)) << bad;
  }
}

TEST(ExperimentDesign, FailureSeedFitsTheParameter) {
  for (const std::uint64_t seed :
       {0ULL, 1ULL, 7ULL, 0xFFFFFFULL, 0x1000000ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    const std::uint32_t s = ex::failure_seed(seed);
    EXPECT_GE(s, 1U);
    EXPECT_LE(s, 16777215U);
  }
  EXPECT_EQ(ex::failure_seed(7), 7U);  // small seeds map to themselves
  EXPECT_NE(ex::failure_seed(1), ex::failure_seed(2));
}

TEST(ExperimentDesign, ValidateNamesTheField) {
  ex::ExperimentDesign d = ex::default_design(true);
  EXPECT_EQ(ex::validate(d), "");
  d.controllers = ex::builtin_controllers({"pid", "nope"});
  EXPECT_NE(ex::validate(d).find("unknown controller 'nope'"), std::string::npos);
  d = ex::default_design(true);
  d.seed_count = 0;
  EXPECT_EQ(ex::validate(d).rfind("seeds", 0), 0U);
  d = ex::default_design(true);
  d.failure_on_s = d.duration_s;
  EXPECT_EQ(ex::validate(d).rfind("failure-on", 0), 0U);
  d = ex::default_design(true);
  d.controllers = ex::builtin_controllers({"pid", "pid"});
  EXPECT_NE(ex::validate(d).find("twice"), std::string::npos);
}

TEST(ExperimentDesign, JsonRoundTripAndDifference) {
  ex::ExperimentDesign d = ex::default_design(false);
  d.seed_count = 9;
  d.wind_east_m_s = -2.5;
  const ex::ExperimentDesign back = ex::design_from_json(ex::to_json(d));
  EXPECT_EQ(ex::design_difference(d, back), "");
  ex::ExperimentDesign other = d;
  other.seed_count = 3;
  other.plan = "rect";
  EXPECT_EQ(ex::design_difference(d, other), "plan, seed_count");
  nlohmann::json j = ex::to_json(d);
  j.erase("plan");
  EXPECT_THROW(ex::design_from_json(j), std::invalid_argument);
}

// A plan's landing is checked with each condition's FW_LND_* (a design condition may set them),
// not with the defaults only: a 45 m approach 400 m out is above the 5 deg slope (34.6 m there)
// and under an 8 deg one.
TEST(ExperimentPlan, LandingsAreCheckedWithEachConditionsParameters) {
  ex::ExperimentDesign d = ex::default_design(true);
  ex::ExperimentPlan plan;
  plan.mission.resize(2);
  plan.mission[0].north_m = 400.0F;
  plan.mission[0].alt_m = 45.0F;
  plan.mission[1].command = fc::MissionCommand::Land;
  plan.mission[1].north_m = 800.0F;
  for (ex::ConditionDef& k : d.conditions) k.params.emplace_back("FW_LND_ANG", 8.0);
  ASSERT_EQ(ex::validate(d), "");
  EXPECT_EQ(ex::check_experiment_plan(d, plan), "");
  d.conditions.back().params.clear();  // this one flies the default 5 deg
  const std::string bad = ex::check_experiment_plan(d, plan);
  EXPECT_EQ(bad.rfind("condition '" + d.conditions.back().name + "', controller '", 0), 0U) << bad;
  EXPECT_NE(bad.find("mission.items[1] (NAV_LAND): the item before NAV_LAND"), std::string::npos)
      << bad;
}
