// SPDX-License-Identifier: MIT
// QGroundControl-like plans (tests/plans, written here from QGC's .plan format): the fixed-wing
// ones load and two of them fly in closed loop (a speed change and a DO_JUMP loop, about 2 and 3
// minutes of simulated flight); the unflyable ones (tests/plans/rejected) are refused when read,
// naming the item and the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "scenario_fixture.hpp"
#include "sim/plan/qgc_plan.hpp"

namespace {

const std::filesystem::path kPlans = FWFAIL_PLAN_DIR;

TEST(PlanFolder, EveryFlyablePlanLoads) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kPlans)) {
    if (e.path().extension() != ".plan") continue;
    ++n;
    EXPECT_NO_THROW(sim::read_plan_file(e.path())) << e.path();
  }
  EXPECT_EQ(n, 5U);
  // The older item format (params[4] + coordinate) is the same mission as the current one.
  const auto now = sim::read_plan_file(kPlans / "speed_change.plan");
  const auto old = sim::read_plan_file(kPlans / "older_format.plan");
  ASSERT_EQ(old.items.size(), now.items.size());
  for (std::size_t k = 0; k < now.items.size(); ++k) {
    EXPECT_EQ(old.items[k].command, now.items[k].command);
    EXPECT_EQ(old.items[k].north_m, now.items[k].north_m);
    EXPECT_EQ(old.items[k].alt_m, now.items[k].alt_m);
  }
}

TEST(PlanFolder, EachRejectedPlanNamesItsItemAndReason) {
  const std::vector<std::pair<std::string, std::string>> expected{
      {"loiter_turns.plan",
       "mission.items[1]: field 'command' = 18 is not supported: "
       "NAV_LOITER_TURNS is refused by PX4 v1.10 at upload"},
      {"jump_to_itself.plan", "mission.items[2] (DO_JUMP): DO_JUMP back to itself"},
      {"jump_no_target.plan",
       "mission.items[2] (DO_JUMP): field 'params[0]' (target doJumpId) "
       "= 9: no item has doJumpId 9"},
      {"jump_before_land.plan", "mission.items[3] (NAV_LAND): NAV_LAND needs a waypoint before it"},
      {"throttle_change.plan", "mission.items[1] (DO_CHANGE_SPEED): field 'params[2]' (throttle)"},
      {"takeoff_pitch.plan", "mission.items[0] (NAV_TAKEOFF): take-off pitch"},
      {"land_steep.plan", "mission.items[2] (NAV_LAND): the item before NAV_LAND must be"},
      {"set_servo.plan", "mission.items[1]: field 'command' = 183 is not supported: DO_SET_SERVO"},
      {"survey.plan", "mission.items[1]: field 'type' = \"ComplexItem\" is not supported"},
  };
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kPlans / "rejected")) {
    if (e.path().extension() == ".plan") ++n;
  }
  EXPECT_EQ(n, expected.size());
  for (const auto& [file, message] : expected) {
    std::string error = "no error";
    try {
      sim::read_plan_file(kPlans / "rejected" / file);
    } catch (const sim::PlanFileError& ex) {
      error = ex.what();
    }
    EXPECT_NE(error.find(message), std::string::npos) << file << ": " << error;
  }
}

struct Flown {
  sim::sitl::FlightSummary summary;
  std::vector<std::size_t> order;  ///< mission items in the order they were flown to
  std::vector<double> ias;         ///< m/s, one sample a second
};

Flown fly(const std::filesystem::path& file, double duration_s) {
  const sim::LocalPlan plan = sim::read_plan_file(file);
  auto app = scenario::flight_app(plan.items);
  sim::sitl::Scenario sc;
  sc.seed = 5;
  sc.duration_s = duration_s;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, plan.items);
  Flown f;
  std::uint64_t next_sample_us = 0;
  while (run.step()) {
    const std::size_t i = app->status().mission_index;
    if (f.order.empty() || f.order.back() != i) f.order.push_back(i);
    if (run.now_us() >= next_sample_us) {
      f.ias.push_back(run.truth().airspeed_ias);
      next_sample_us += 1'000'000;
    }
  }
  f.summary = run.summary();
  return f;
}

double mean(const std::vector<double>& v, std::size_t from_s, std::size_t to_s) {
  double s = 0.0;
  for (std::size_t k = from_s; k < to_s; ++k) s += v.at(k);
  return s / static_cast<double>(to_s - from_s);
}

// DO_CHANGE_SPEED 19 m/s after the second item: trim airspeed (15 m/s) before, 19 m/s after.
TEST(PlanFlight, SpeedChangePlanFliesTheNewAirspeed) {
  const Flown f = fly(kPlans / "speed_change.plan", 200.0);
  std::printf("speed_change.plan: %s after %.1f s, %.0f m\n",
              std::string(sim::sitl::to_string(f.summary.end)).c_str(), f.summary.duration_s,
              f.summary.distance_m);
  EXPECT_EQ(f.summary.end, sim::sitl::FlightEnd::MissionFinished);
  EXPECT_FALSE(f.summary.crashed);
  EXPECT_EQ(f.summary.faults, 0U);
  EXPECT_EQ(f.order, (std::vector<std::size_t>{0, 1, 3, 4}));  // the DO item is passed at once
  ASSERT_GT(f.ias.size(), 90U);
  EXPECT_NEAR(mean(f.ias, 20, 30), 15.0, 1.0);  // before the change (the climb is over by 20 s)
  EXPECT_NEAR(mean(f.ias, f.ias.size() - 20, f.ias.size()), 19.0, 1.0);
}

// DO_JUMP back to item 1 once: items 1 and 2 are flown twice, then the mission goes on.
TEST(PlanFlight, DoJumpPlanFliesItsLoopTwice) {
  const Flown f = fly(kPlans / "do_jump.plan", 300.0);
  std::printf("do_jump.plan: %s after %.1f s, %.0f m\n",
              std::string(sim::sitl::to_string(f.summary.end)).c_str(), f.summary.duration_s,
              f.summary.distance_m);
  EXPECT_EQ(f.summary.end, sim::sitl::FlightEnd::MissionFinished);
  EXPECT_FALSE(f.summary.crashed);
  EXPECT_EQ(f.summary.faults, 0U);
  EXPECT_EQ(f.order, (std::vector<std::size_t>{0, 1, 2, 1, 2, 4}));
  // Take-off 200 m, then 300 + 400 + 500 + 400 + 400 m: the loop's 900 m flown twice.
  EXPECT_GT(f.summary.distance_m, 2000.0);
}

// geofence.plan: an inclusion square (north -100..400 m, east -100..600 m) that the mission's
// 600 m leg north leaves, and an exclusion circle (50 m about 200 m north, 500 m east) on the leg
// back south. GF_ACTION 1 (PX4 v1.10's default): each breach is counted with its time and the
// mission goes on to its end.
TEST(PlanFlight, GeofencePlanReportsEachBreachAndFliesOn) {
  const sim::LocalPlan plan = sim::read_plan_file(kPlans / "geofence.plan");
  ASSERT_EQ(plan.fence.polygon_count(), 1U);
  ASSERT_EQ(plan.fence.circle_count(), 1U);
  EXPECT_EQ(plan.rally.count(), 2U);
  auto app = scenario::flight_app(plan.items);
  app->app().load_geofence(plan.fence);
  sim::sitl::Scenario sc;
  sc.seed = 5;
  sc.duration_s = 200.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, plan.items);
  struct Breach {
    double t_s;
    double north_m;
    double east_m;
  };
  std::vector<Breach> breaches;
  while (run.step()) {
    const fw::FlightStatus& s = app->app().status();
    if (s.geofence_breaches != breaches.size()) {
      breaches.push_back({static_cast<double>(s.geofence_breach_us) * 1e-6, run.truth().pos_ned.x(),
                          run.truth().pos_ned.y()});
      std::printf("geofence.plan: breach %zu at %.1f s, %.0f m north, %.0f m east\n",
                  breaches.size(), breaches.back().t_s, breaches.back().north_m,
                  breaches.back().east_m);
    }
  }
  const sim::sitl::FlightSummary& sum = run.summary();
  EXPECT_EQ(sum.end, sim::sitl::FlightEnd::MissionFinished);
  EXPECT_FALSE(sum.crashed);
  EXPECT_EQ(app->app().status().nav_state, fc::NavState::Mission);  // warn: the mode is kept
  ASSERT_EQ(breaches.size(), 2U);
  // Leaving the square northwards: past 400 m north (the check runs every 200 ms, 3 m at 15 m/s).
  EXPECT_GT(breaches[0].north_m, 400.0);
  EXPECT_LT(breaches[0].north_m, 410.0);
  EXPECT_GT(breaches[0].t_s, 20.0);
  // Entering the circle southwards on the east leg.
  EXPECT_GT(breaches[1].t_s, breaches[0].t_s);
  EXPECT_NEAR(breaches[1].north_m, 250.0, 10.0);
  EXPECT_NEAR(breaches[1].east_m, 500.0, 30.0);
}

}  // namespace
