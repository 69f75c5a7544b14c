// SPDX-License-Identifier: MIT
// Closed loop: the failsafes of PX4 v1.10's commander in the firmware's flight application. The
// receiver going silent, the ground station's heartbeats stopping and a corrupt state are made
// between the runner and the application (LinkFaults); the physics flies the true state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "scenario_fixture.hpp"
#include "shared/core/schedule.hpp"
#include "sim/sitl/missions.hpp"

namespace {

constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kS = 1'000'000;

/// What goes wrong on the links, in sim time.
struct Faults {
  std::uint64_t rc_stop_us = kNever;   ///< no new RC frame from here (the last one is kept)
  std::uint64_t rc_back_us = kNever;   ///< frames again from here
  std::uint64_t gcs_from_us = kNever;  ///< GCS HEARTBEAT at 1 Hz from here ...
  std::uint64_t gcs_stop_us = kNever;  ///< ... until here
  std::uint64_t nan_from_us = kNever;  ///< state with a NaN body rate in [from, to)
  std::uint64_t nan_to_us = kNever;
  bool stabilized = false;  ///< the pilot selects Stabilized at the start
};

/// The runner's autopilot: applies the faults, then ticks the flight application; records the
/// failsafe's events and the commands of every tick.
class LinkFaults final : public sim::sitl::Autopilot {
 public:
  LinkFaults(sim::sitl::FlightAppAutopilot& inner, const Faults& f) : inner_(inner), f_(f) {
    if (f_.stabilized) inner_.app().set_mode(fc::FlightMode::Stabilized);
  }
  fc::ActuatorCommands tick(std::uint64_t now, const fc::VehicleState& state,
                            const hal::RcFrame& rc) override {
    if (now < f_.rc_stop_us || now >= f_.rc_back_us) last_rc_ = rc;
    if (now >= f_.gcs_from_us && now < f_.gcs_stop_us && (now - f_.gcs_from_us) % kS == 0) {
      inner_.app().on_gcs_heartbeat(now);
    }
    fc::VehicleState s = state;
    if (now >= f_.nan_from_us && now < f_.nan_to_us) s.rates_b.x() = std::nanf("");
    const fc::ActuatorCommands c = inner_.tick(now, s, last_rc_);
    const fw::FlightStatus& st = inner_.app().status();
    if (st.failsafe_event) events.push_back(*st.failsafe_event);
    commands.push_back(c);
    nav.push_back(st.nav_state);
    return c;
  }
  sim::sitl::AutopilotStatus status() const override { return inner_.status(); }

  std::vector<fc::FailsafeEvent> events;
  std::vector<fc::ActuatorCommands> commands;  ///< one per tick (tick k at k * 4 ms)
  std::vector<fc::NavState> nav;

 private:
  sim::sitl::FlightAppAutopilot& inner_;
  Faults f_;
  hal::RcFrame last_rc_{};
};

std::size_t tick_at(std::uint64_t t_us) {
  return static_cast<std::size_t>(t_us / fc::kBaseTickUs);
}

bool all_zero(const fc::ActuatorCommands& c) {
  for (float v : c.value) {
    if (v != 0.0F) return false;
  }
  return true;
}

struct Flight {
  std::unique_ptr<sim::sitl::FlightAppAutopilot> app;
  std::unique_ptr<LinkFaults> faults;
  sim::sitl::FlightSummary summary;
  std::vector<double> alt_m;  ///< per tick
  std::vector<Eigen::Vector2d> ne_m;
};

/// The rectangle mission (300 m x 200 m at 40 m) from the air at 50 m, 15 m/s.
Flight fly(const Faults& f, double duration_s,
           std::initializer_list<fc::ParamAssignment> params = {},
           bool stop_at_mission_end = false) {
  static const auto mission = sim::sitl::rectangle_mission();
  fc::ParamStore store{fw::kParamTable};
  store.set_all(sim::sitl::sitl_param_overrides());
  store.set("LAUN_ALL_ON", 0.0F);
  for (const auto& p : params)
    EXPECT_EQ(store.set(p.name, p.value), fc::ParamError::None) << p.name;
  Flight out;
  out.app = std::make_unique<sim::sitl::FlightAppAutopilot>(store, mission);
  out.faults = std::make_unique<LinkFaults>(*out.app, f);
  sim::sitl::Scenario sc = scenario::in_air(50.0, 15.0);
  sc.seed = 5;
  sc.duration_s = duration_s;
  sc.stop_when_mission_finished = stop_at_mission_end;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *out.faults, mission);
  while (run.step()) {
    out.alt_m.push_back(-run.truth().pos_ned.z());
    out.ne_m.push_back(run.truth().pos_ned.head<2>());
  }
  out.summary = run.summary();
  return out;
}

TEST(FailsafeFlight, RcFramesStopInAMissionAndTheMissionGoesOn) {
  // PX4 v1.10: in a mission RC loss alone is ignored (NAV_RCL_ACT 2 acts only in manual modes).
  Faults f;
  f.rc_stop_us = 20 * kS;
  const Flight lost = fly(f, 300.0, {}, true);
  const Flight clean = fly(Faults{}, 300.0, {}, true);
  ASSERT_EQ(lost.faults->events.size(), 1U);
  const fc::FailsafeEvent& e = lost.faults->events[0];
  // Last frame at 19.996 s; lost once older than COM_RC_LOSS_T = 0.5 s, decided on the next of
  // the failsafe's 50 Hz ticks (tick index 4 modulo 5): 20.516 s.
  EXPECT_EQ(e.time_us, 20'516'000U);
  EXPECT_EQ(e.causes_after, fc::failsafe_cause::kRcLoss);
  EXPECT_EQ(e.from, fc::NavState::Mission);
  EXPECT_EQ(e.to, fc::NavState::Mission);
  EXPECT_EQ(lost.summary.end, sim::sitl::FlightEnd::MissionFinished);
  EXPECT_TRUE(lost.app->app().failsafe().rc_lost());
  // The same flight, command for command, as without the loss.
  ASSERT_EQ(lost.faults->commands.size(), clean.faults->commands.size());
  for (std::size_t k = 0; k < clean.faults->commands.size(); ++k) {
    ASSERT_EQ(lost.faults->commands[k].value, clean.faults->commands[k].value) << "tick " << k;
  }
  EXPECT_TRUE(clean.faults->events.empty());
}

TEST(FailsafeFlight, RcLossInStabilizedReturnsHome) {
  // Sticks centred, throttle stick low: Stabilized glides wings level, motor off.
  Faults glide;
  glide.stabilized = true;
  Faults lost = glide;
  lost.rc_stop_us = 5 * kS;
  const Flight g = fly(glide, 40.0);
  const Flight r = fly(lost, 40.0);  // NAV_RCL_ACT default 2: return
  EXPECT_TRUE(g.faults->events.empty());
  ASSERT_FALSE(r.faults->events.empty());
  const fc::FailsafeEvent& e = r.faults->events[0];
  EXPECT_EQ(e.time_us, 5'516'000U);
  EXPECT_EQ(e.from, fc::NavState::Stabilized);
  EXPECT_EQ(e.to, fc::NavState::Return);
  EXPECT_EQ(r.app->app().mode(), fc::FlightMode::Return);
  // Climb to RTL_RETURN_ALT where the return began, fly home, descend to RTL_DESCEND_ALT, loiter.
  const fc::MissionPhase phase = r.app->app().position_status().phase;
  EXPECT_TRUE(phase != fc::MissionPhase::Takeoff && phase != fc::MissionPhase::Items)
      << to_string(phase);
  EXPECT_LT(r.ne_m.back().norm(), 150.0);  // over home, on the loiter circle
  // The glide has the motor off and sinks; the return climbs towards RTL_RETURN_ALT (100 m).
  const std::size_t at_loss = tick_at(5'516'000);
  for (std::size_t k = 0; k < at_loss; ++k)
    EXPECT_EQ(g.faults->commands[k][fc::Actuator::Thr], 0.0F);
  EXPECT_LT(g.alt_m.back(), g.alt_m[at_loss] - 20.0);
  EXPECT_GT(r.alt_m.back(), r.alt_m[at_loss] + 10.0);
  EXPECT_FALSE(r.summary.crashed);
}

TEST(FailsafeFlight, RcLossHoldLoitersAndEndsWhenRcIsBack) {
  Faults f;
  f.stabilized = true;
  f.rc_stop_us = 5 * kS;
  f.rc_back_us = 45 * kS;
  const Flight h = fly(f, 50.0, {{"NAV_RCL_ACT", 1.0F}});
  ASSERT_EQ(h.faults->events.size(), 2U);
  EXPECT_EQ(h.faults->events[0].to, fc::NavState::Hold);
  EXPECT_EQ(h.faults->events[0].time_us, 5'516'000U);
  EXPECT_EQ(h.faults->events[1].time_us, 45'016'000U);  // the decision after the first frame back
  EXPECT_EQ(h.faults->events[1].from, fc::NavState::Hold);
  EXPECT_EQ(h.faults->events[1].to, fc::NavState::Stabilized);
  EXPECT_EQ(h.faults->events[1].causes_after, 0U);
  // Hold: a NAV_LOITER_RAD (50 m) circle about the point of loss, so never far from it.
  const Eigen::Vector2d at = h.ne_m[tick_at(5'516'000)];
  double farthest = 0.0;
  for (std::size_t k = tick_at(15 * kS); k < tick_at(45 * kS); ++k)
    farthest = std::max(farthest, (h.ne_m[k] - at).norm());
  EXPECT_LT(farthest, 150.0);
  EXPECT_FALSE(h.summary.crashed);
}

TEST(FailsafeFlight, RcLossLandLandsStraightAhead) {
  // NAV_RCL_ACT 3: PX4 AUTO_LAND for a fixed wing: the landing point is where the loss happened,
  // no approach line: hold the heading, descend, flare, touch down.
  Faults f;
  f.stabilized = true;
  f.rc_stop_us = 5 * kS;
  const Flight l = fly(f, 200.0, {{"NAV_RCL_ACT", 3.0F}});
  ASSERT_EQ(l.faults->events.size(), 1U);
  EXPECT_EQ(l.faults->events[0].to, fc::NavState::Land);
  EXPECT_EQ(l.faults->events[0].time_us, 5'516'000U);
  const Eigen::Vector2d at = l.ne_m[tick_at(5'516'000)];
  const Eigen::Vector2d end = l.ne_m.back();
  std::printf("land failsafe: %s after %.1f s, %.0f m from the point of loss\n",
              std::string(sim::sitl::to_string(l.summary.end)).c_str(), l.summary.duration_s,
              (end - at).norm());
  EXPECT_EQ(l.summary.end, sim::sitl::FlightEnd::Touchdown);
  EXPECT_FALSE(l.summary.crashed);
  EXPECT_LT((end - at).norm(), 1500.0);
}

TEST(FailsafeFlight, RcLossTerminateGivesSafeOutputsLatched) {
  Faults glide;
  glide.stabilized = true;
  Faults f = glide;
  f.rc_stop_us = 5 * kS;
  f.rc_back_us = 6 * kS;
  const Flight g = fly(glide, 8.0, {{"NAV_RCL_ACT", 5.0F}});
  const Flight t = fly(f, 8.0, {{"NAV_RCL_ACT", 5.0F}});
  ASSERT_EQ(t.faults->events.size(), 2U);  // RC loss -> termination; RC back, still terminated
  EXPECT_EQ(t.faults->events[0].to, fc::NavState::Termination);
  EXPECT_EQ(t.faults->events[0].time_us, 5'516'000U);
  EXPECT_EQ(t.faults->events[1].time_us, 6'016'000U);
  EXPECT_EQ(t.faults->events[1].to, fc::NavState::Termination);
  const std::size_t at = tick_at(5'516'000);
  ASSERT_EQ(t.faults->commands.size(), g.faults->commands.size());
  for (std::size_t k = 0; k < at; ++k) {
    ASSERT_EQ(t.faults->commands[k].value, g.faults->commands[k].value) << "tick " << k;
  }
  bool glide_moves_surfaces = false;
  for (std::size_t k = at; k < t.faults->commands.size(); ++k) {
    EXPECT_TRUE(all_zero(t.faults->commands[k])) << "tick " << k;
    glide_moves_surfaces = glide_moves_surfaces || !all_zero(g.faults->commands[k]);
  }
  EXPECT_TRUE(glide_moves_surfaces);  // the zeros are the failsafe's, not the glide's
}

TEST(FailsafeFlight, DataLinkLossInAMissionTakesNavDllAct) {
  // GCS heartbeats from 0 to 19 s; COM_DL_LOSS_T 10 s: lost at the first decision after 29 s.
  Faults f;
  f.gcs_from_us = 0;
  f.gcs_stop_us = 20 * kS;
  const Flight off = fly(f, 60.0);  // NAV_DLL_ACT default 0: the mission goes on
  ASSERT_EQ(off.faults->events.size(), 1U);
  EXPECT_EQ(off.faults->events[0].time_us, 29'016'000U);
  EXPECT_EQ(off.faults->events[0].causes_after, fc::failsafe_cause::kDataLinkLoss);
  EXPECT_EQ(off.faults->events[0].to, fc::NavState::Mission);
  EXPECT_EQ(off.app->app().position_status().phase, fc::MissionPhase::Items);

  const Flight rtl = fly(f, 60.0, {{"NAV_DLL_ACT", 2.0F}});
  ASSERT_EQ(rtl.faults->events.size(), 1U);
  EXPECT_EQ(rtl.faults->events[0].time_us, 29'016'000U);
  EXPECT_EQ(rtl.faults->events[0].to, fc::NavState::Return);
  const fc::MissionPhase phase = rtl.app->app().position_status().phase;
  EXPECT_TRUE(phase == fc::MissionPhase::RtlClimb || phase == fc::MissionPhase::RtlReturn)
      << to_string(phase);
  EXPECT_GT(rtl.alt_m.back(), 55.0);  // climbing from the mission's 40 m to 100 m
}

TEST(FailsafeFlight, NonFiniteStateHoldsThenGivesSafeOutputsThenRecovers) {
  Faults f;
  f.nan_from_us = 20 * kS;
  f.nan_to_us = 22 * kS;  // 2 s of corrupt states
  const Flight n = fly(f, 40.0);
  const auto& c = n.faults->commands;
  // Within FW_FS_STATE_T (0.5 s) the last commands are held; then throttle off, surfaces centred.
  const std::size_t first_bad = tick_at(20 * kS);
  for (std::size_t k = first_bad; k < tick_at(22 * kS); ++k) {
    // The last good state at 19.996 s: lost at the first decision more than 0.5 s later.
    if (k < tick_at(20'516'000)) {
      EXPECT_EQ(c[k].value, c[first_bad - 1].value) << "tick " << k;
    } else {
      EXPECT_TRUE(all_zero(c[k])) << "tick " << k;
      EXPECT_EQ(n.faults->nav[k], fc::NavState::NoState);
    }
  }
  // Good states from 22 s: flying again at the next decision.
  EXPECT_TRUE(all_zero(c[tick_at(22'012'000)]));
  EXPECT_FALSE(all_zero(c[tick_at(22'016'000)]));
  ASSERT_EQ(n.faults->events.size(), 2U);
  EXPECT_EQ(n.faults->events[0].time_us, 20'516'000U);
  EXPECT_EQ(n.faults->events[0].to, fc::NavState::NoState);
  EXPECT_EQ(n.faults->events[1].time_us, 22'016'000U);
  EXPECT_EQ(n.faults->events[1].to, fc::NavState::Mission);
  EXPECT_FALSE(n.summary.crashed);
  EXPECT_EQ(n.app->app().status().nonfinite_state_count, 500U);
}

}  // namespace
