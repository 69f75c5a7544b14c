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
  std::uint64_t gcs_back_us = kNever;  ///< and again from here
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
    const bool gcs_on = (now >= f_.gcs_from_us && now < f_.gcs_stop_us) || now >= f_.gcs_back_us;
    if (gcs_on && (now - f_.gcs_from_us) % kS == 0) {
      inner_.app().on_gcs_heartbeat(now);
    }
    fc::VehicleState s = state;
    if (now >= f_.nan_from_us && now < f_.nan_to_us) s.rates_b.x() = std::nanf("");
    const fc::ActuatorCommands c = inner_.tick(now, s, last_rc_);
    const fw::FlightStatus& st = inner_.app().status();
    if (st.failsafe_event) events.push_back(*st.failsafe_event);
    commands.push_back(c);
    nav.push_back(st.nav_state);
    stage.push_back(st.recovery_stage);
    return c;
  }
  sim::sitl::AutopilotStatus status() const override { return inner_.status(); }

  std::vector<fc::FailsafeEvent> events;
  std::vector<fc::ActuatorCommands> commands;  ///< one per tick (tick k at k * 4 ms)
  std::vector<fc::NavState> nav;
  std::vector<fc::RecoveryStage> stage;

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

/// The first tick at or after `from` whose recovery stage is `s`; kNever if none.
std::uint64_t first_stage_us(const LinkFaults& l, fc::RecoveryStage s, std::size_t from = 0) {
  for (std::size_t k = from; k < l.stage.size(); ++k) {
    if (l.stage[k] == s) return k * fc::kBaseTickUs;
  }
  return kNever;
}

/// degE7 of latitude for `north_m` north of the simulators' home (the HIL projection's scale).
float lat_e7(double north_m) {
  return static_cast<float>(fc::kSimulatorHome.lat_e7 +
                            std::lround(north_m / (6'371'000.0 * 1e-7 * 3.14159265358979 / 180.0)));
}

TEST(FailsafeFlight, RcLossAutoRecoveryLoitersThenTerminates) {
  // NAV_RCL_ACT 4 (CASA rules): loiter where RC was lost for NAV_RCL_LT, then terminate.
  Faults f;
  f.stabilized = true;
  f.rc_stop_us = 5 * kS;
  const Flight r = fly(f, 20.0, {{"NAV_RCL_ACT", 4.0F}, {"NAV_RCL_LT", 10.0F}});
  ASSERT_EQ(r.faults->events.size(), 2U);
  EXPECT_EQ(r.faults->events[0].time_us, 5'516'000U);
  EXPECT_EQ(r.faults->events[0].from, fc::NavState::Stabilized);
  EXPECT_EQ(r.faults->events[0].to, fc::NavState::RcRecover);
  // The loiter point is reached at once (it is where the aircraft was); 10 s later the request,
  // taken by the failsafe's next decision: within one position step and one decision of 15.516 s.
  const std::uint64_t t_end = r.faults->events[1].time_us;
  std::printf("rc auto-recovery: loiter from 5.516 s, termination at %.3f s\n", t_end * 1e-6);
  EXPECT_GE(t_end, 15'516'000U);
  EXPECT_LE(t_end, 15'556'000U);
  EXPECT_EQ(r.faults->events[1].from, fc::NavState::RcRecover);
  EXPECT_EQ(r.faults->events[1].to, fc::NavState::Termination);
  // The loiter: a NAV_LOITER_RAD circle about the point of loss, at its height.
  const std::size_t at = tick_at(5'516'000);
  // The request comes on a position-control step, the failsafe acts on its next decision.
  const std::uint64_t t_request = first_stage_us(*r.faults, fc::RecoveryStage::Terminate);
  EXPECT_LT(t_request, t_end);
  EXPECT_GE(t_request + 20'000U, t_end);
  double farthest = 0.0;
  for (std::size_t k = at; k < tick_at(t_end); ++k) {
    if (k < tick_at(t_request)) {
      EXPECT_EQ(r.faults->stage[k], fc::RecoveryStage::RcLoiter) << "tick " << k;
    }
    EXPECT_FALSE(all_zero(r.faults->commands[k])) << "tick " << k;
    farthest = std::max(farthest, (r.ne_m[k] - r.ne_m[at]).norm());
  }
  EXPECT_LT(farthest, 150.0);
  EXPECT_GT(farthest, 50.0);  // it circles, it does not glide on
  for (std::size_t k = tick_at(t_end); k < r.faults->commands.size(); ++k) {
    EXPECT_TRUE(all_zero(r.faults->commands[k])) << "tick " << k;
  }
}

TEST(FailsafeFlight, DataLinkAutoRecoveryFliesCommsHoldAirfieldHomeThenTerminates) {
  // NAV_DLL_ACT 4: the comms hold over home at 60 m for 5 s, the airfield home 300 m north at
  // 80 m for 5 s, then termination. Heartbeats 0-19 s: lost at 29.016 s.
  Faults f;
  f.gcs_from_us = 0;
  f.gcs_stop_us = 20 * kS;
  const std::initializer_list<fc::ParamAssignment> params{
      {"NAV_DLL_ACT", 4.0F},
      {"NAV_DLL_CH_LAT", lat_e7(0.0)},
      {"NAV_DLL_CH_LON", static_cast<float>(fc::kSimulatorHome.lon_e7)},
      {"NAV_DLL_CH_ALT", 60.0F},
      {"NAV_DLL_CH_T", 5.0F},
      {"NAV_AH_LAT", lat_e7(300.0)},
      {"NAV_AH_LON", static_cast<float>(fc::kSimulatorHome.lon_e7)},
      {"NAV_AH_ALT", 80.0F},
      {"NAV_DLL_AH_T", 5.0F}};
  const Flight d = fly(f, 150.0, params);
  const LinkFaults& l = *d.faults;
  ASSERT_GE(l.events.size(), 2U);
  EXPECT_EQ(l.events[0].time_us, 29'016'000U);
  EXPECT_EQ(l.events[0].to, fc::NavState::DataLinkRecover);
  EXPECT_EQ(first_stage_us(l, fc::RecoveryStage::CommsHold), 29'016'000U);
  const std::uint64_t t_ah = first_stage_us(l, fc::RecoveryStage::AirfieldHome);
  const std::uint64_t t_term = first_stage_us(l, fc::RecoveryStage::Terminate);
  ASSERT_NE(t_ah, kNever);
  ASSERT_NE(t_term, kNever);
  std::printf(
      "datalink auto-recovery: comms hold from 29.016 s, airfield home from %.2f s, "
      "termination requested at %.2f s\n",
      t_ah * 1e-6, t_term * 1e-6);
  // Each stage ends 5 s after its circle was reached: over the comms hold point at 60 m, then
  // over the airfield home at 80 m (within the acceptance: 1.2 * 50 m, 10 m in height).
  const auto near_at = [&](std::uint64_t t, const Eigen::Vector2d& p, double alt) {
    const std::size_t k = tick_at(t - 5 * kS);
    EXPECT_LT((d.ne_m[k] - p).norm(), 75.0) << t;
    EXPECT_NEAR(d.alt_m[k], alt, 10.5) << t;
  };
  near_at(t_ah, Eigen::Vector2d(0.0, 0.0), 60.0);
  near_at(t_term, Eigen::Vector2d(300.0, 0.0), 80.0);
  EXPECT_GT(t_ah, 29'016'000U + 5 * kS);
  EXPECT_GT(t_term, t_ah + 5 * kS);
  // The failsafe terminates at its next decision: safe outputs from then on, latched.
  const fc::FailsafeEvent& e = l.events.back();
  EXPECT_EQ(e.to, fc::NavState::Termination);
  EXPECT_GE(e.time_us, t_term);
  EXPECT_LE(e.time_us, t_term + 20'000U);
  for (std::size_t k = tick_at(e.time_us); k < l.commands.size(); ++k) {
    ASSERT_TRUE(all_zero(l.commands[k])) << "tick " << k;
  }
}

TEST(FailsafeFlight, DataLinkBackInTheCommsHoldResumesTheMission) {
  // PX4: regaining the link before the comms hold's wait ends returns to the mission (no
  // stay_in_failsafe yet); the mission's interrupted item is flown again.
  Faults f;
  f.gcs_from_us = 0;
  f.gcs_stop_us = 20 * kS;
  f.gcs_back_us = 35 * kS;
  const Flight d = fly(f, 45.0,
                       {{"NAV_DLL_ACT", 4.0F},
                        {"NAV_DLL_CH_LAT", lat_e7(0.0)},
                        {"NAV_DLL_CH_LON", static_cast<float>(fc::kSimulatorHome.lon_e7)},
                        {"NAV_DLL_CH_ALT", 60.0F},
                        {"NAV_AH_LAT", lat_e7(300.0)},
                        {"NAV_AH_LON", static_cast<float>(fc::kSimulatorHome.lon_e7)},
                        {"NAV_AH_ALT", 80.0F}});
  const LinkFaults& l = *d.faults;
  ASSERT_EQ(l.events.size(), 2U);
  EXPECT_EQ(l.events[0].to, fc::NavState::DataLinkRecover);
  EXPECT_EQ(l.events[1].time_us, 35'016'000U);
  EXPECT_EQ(l.events[1].from, fc::NavState::DataLinkRecover);
  EXPECT_EQ(l.events[1].to, fc::NavState::Mission);
  EXPECT_EQ(l.stage.back(), fc::RecoveryStage::None);
  EXPECT_EQ(d.app->app().position_status().phase, fc::MissionPhase::Items);
  EXPECT_EQ(d.app->app().failsafe().data_link_loss_count(), 1U);
}

}  // namespace
