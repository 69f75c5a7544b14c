// SPDX-License-Identifier: MIT
// The onboard estimator in shadow mode: the flight application flies the rectangle mission on
// the true state (pinned: the comparison needs a flight the estimate does not steer) while a
// filter of its own (shared/estimation) takes the simulator's sensor samples each tick. Its output
// is compared with the truth of the same instant: attitude error after alignment, horizontal
// position error, wind error from 60 s on, and the normalised estimation error squared (NEES) of
// attitude and position against the 95% chi-square interval for 3 degrees of freedom.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "scenario_fixture.hpp"
#include "sim/sitl/estimator_feed.hpp"
#include "sim/sitl/missions.hpp"

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// The chi-square distribution with 3 degrees of freedom: its 2.5% and 97.5% quantiles.
constexpr double kChi2Lo3 = 0.2158;
constexpr double kChi2Hi3 = 9.3484;

struct ShadowResult {
  double align_s = -1.0;
  double att_rms_deg = 0.0, att_max_deg = 0.0;
  double att_max_at_s = 0.0;        ///< when the largest attitude error was seen
  double att_max_flight_deg = 0.0;  ///< from 10 s on (after the launch transient)
  double pos_rms_m = 0.0;
  double outage_max_pos_err_m = 0.0;  ///< horizontal, during the GPS outage
  double wind_max_err_m_s = 0.0;      ///< from 60 s on
  double nees_att_inside = 0.0, nees_pos_inside = 0.0;
  std::size_t samples = 0;
  fc::EkfStatus status;
  sim::sitl::FlightSummary summary;
};

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.angle() * aa.axis();
}

/// GPS samples dropped inside [from, to), us (none by default).
struct GpsOutage {
  std::uint64_t from_us = 0, to_us = 0;
};

ShadowResult fly_shadow(const sim::sitl::Scenario& sc, GpsOutage outage = {}) {
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission);
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  fc::Ekf ekf(sim::sitl::ekf_config_for(sim::sitl::sensor_config(sc)));
  const double dt = 1.0 / (sc.physics_rate_hz / static_cast<double>(sc.control_divider));
  ShadowResult r;
  double att_sq = 0.0, pos_sq = 0.0;
  std::size_t att_in = 0, pos_in = 0;
  for (;;) {
    const sim::TruthState truth = run.truth();  // the instant the sensors sample this tick
    if (!run.step()) break;
    sim::SensorSample sensed = run.sensors();
    const bool no_gps = truth.time_us >= outage.from_us && truth.time_us < outage.to_us;
    if (no_gps) sensed.gps_fresh = false;
    // The drivers' input and the application's feed, on a filter of its own (`landed` unused).
    fw::feed(ekf, sim::sitl::sensor_input(sensed, dt, false));
    const fc::EkfOutput& out = ekf.output();
    if (!out.valid) continue;
    if (r.align_s < 0.0) r.align_s = static_cast<double>(truth.time_us) * 1e-6;
    ++r.samples;
    // Attitude error as a rotation vector in NED (the filter's error convention).
    const Eigen::Vector3d e_att = rotation_vector(truth.q_nb * out.q_nb.cast<double>().conjugate());
    const double att_deg = e_att.norm() * kRadToDeg;
    att_sq += att_deg * att_deg;
    if (att_deg > r.att_max_deg) {
      r.att_max_deg = att_deg;
      r.att_max_at_s = static_cast<double>(truth.time_us) * 1e-6;
    }
    if (truth.time_us >= 10'000'000) r.att_max_flight_deg = std::max(r.att_max_flight_deg, att_deg);
    const Eigen::Vector3d e_pos = truth.pos_ned - out.pos_ned.cast<double>();
    pos_sq += e_pos.head<2>().squaredNorm();
    if (no_gps) r.outage_max_pos_err_m = std::max(r.outage_max_pos_err_m, e_pos.head<2>().norm());
    if (truth.time_us >= 60'000'000) {
      const Eigen::Vector2d e_wind = sc.wind_ned.head<2>() - out.wind_ne_m_s.cast<double>();
      r.wind_max_err_m_s = std::max(r.wind_max_err_m_s, e_wind.norm());
    }
    const fc::ekf::Covariance& p = ekf.covariance();
    const Eigen::Matrix3d p_att = p.block<3, 3>(fc::ekf::kTheta, fc::ekf::kTheta).cast<double>();
    const Eigen::Matrix3d p_pos = p.block<3, 3>(fc::ekf::kPos, fc::ekf::kPos).cast<double>();
    const double nees_att = e_att.dot(p_att.ldlt().solve(e_att));
    const double nees_pos = e_pos.dot(p_pos.ldlt().solve(e_pos));
    att_in += nees_att >= kChi2Lo3 && nees_att <= kChi2Hi3 ? 1 : 0;
    pos_in += nees_pos >= kChi2Lo3 && nees_pos <= kChi2Hi3 ? 1 : 0;
  }
  const double n = static_cast<double>(std::max<std::size_t>(r.samples, 1));
  r.att_rms_deg = std::sqrt(att_sq / n);
  r.pos_rms_m = std::sqrt(pos_sq / n);
  r.nees_att_inside = static_cast<double>(att_in) / n;
  r.nees_pos_inside = static_cast<double>(pos_in) / n;
  r.status = ekf.status();
  r.summary = run.summary();
  return r;
}

void print(const char* what, const ShadowResult& r) {
  const fc::EkfStatus& s = r.status;
  std::printf(
      "estimator shadow (%s): %s after %.1f s, max cross-track %.1f m; aligned at %.2f s; attitude "
      "error %.3f deg RMS, "
      "%.3f deg max (at %.1f s), %.3f deg max from 10 s on; horizontal position error %.3f m RMS; "
      "wind error from 60 s on %.3f m/s max; "
      "NEES inside the 95%% chi-square(3) interval: attitude %.1f%%, position %.1f%%\n"
      "  fused/rejected: gps vel %u/%u, gps pos %u/%u, baro %u/%u, mag %u/%u, airspeed %u/%u, "
      "sideslip %u/%u; resets %u (vel %u, pos %u, hgt %u)\n",
      what, std::string(sim::sitl::to_string(r.summary.end)).c_str(), r.summary.duration_s,
      r.summary.max_cross_track_m, r.align_s, r.att_rms_deg, r.att_max_deg, r.att_max_at_s,
      r.att_max_flight_deg, r.pos_rms_m, r.wind_max_err_m_s, 100.0 * r.nees_att_inside,
      100.0 * r.nees_pos_inside, s.gps_vel.fused, s.gps_vel.rejected, s.gps_pos.fused,
      s.gps_pos.rejected, s.baro.fused, s.baro.rejected, s.mag.fused, s.mag.rejected,
      s.airspeed.fused, s.airspeed.rejected, s.sideslip.fused, s.sideslip.rejected,
      s.filter_reset_count, s.vel_reset_count, s.pos_reset_count, s.hgt_reset_count);
}

sim::sitl::Scenario rectangle_scenario() {
  sim::sitl::Scenario sc;
  sc.state_source = sim::sitl::StateSource::Truth;  // shadow mode: the flight is flown on truth
  sc.seed = 11;
  sc.duration_s = 200.0;
  sc.wind_ned = {2.0, -3.0, 0.0};         // steady, 3.6 m/s
  sc.stop_when_mission_finished = false;  // loiter on after the rectangle: 140 s of wind after 60 s
  return sc;
}

TEST(EstimatorShadow, RectangleMissionOnTruthWithTheEstimatorListening) {
  const ShadowResult r = fly_shadow(rectangle_scenario());
  print("rectangle, steady wind, default sensor noise", r);
  EXPECT_EQ(r.summary.end, sim::sitl::FlightEnd::DurationElapsed);
  EXPECT_TRUE(r.summary.mission_finished);
  EXPECT_GT(r.align_s, 0.0);
  EXPECT_LT(r.align_s, 1.0);  // aligned on the ground before the catapult fires
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.att_max_deg, 3.0);
  EXPECT_LT(r.pos_rms_m, 2.0);
  EXPECT_LT(r.wind_max_err_m_s, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

TEST(EstimatorShadow, RectangleMissionOnTheSweepsWorstSeed) {
  // Seed 4 had the largest attitude RMS of seeds 1..10 (DISABLED_SeedSweep below); about 1 s.
  sim::sitl::Scenario sc = rectangle_scenario();
  sc.seed = 4;
  const ShadowResult r = fly_shadow(sc);
  print("rectangle, steady wind, seed 4", r);
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.att_max_deg, 3.0);
  EXPECT_LT(r.pos_rms_m, 2.0);
  EXPECT_LT(r.wind_max_err_m_s, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

TEST(EstimatorShadow, RectangleMissionInTheExperimentsTurbulence) {
  // The experiment's default light turbulence (Dryden W20 2 m/s) on top of the steady wind: the
  // wind states follow the gusts, so the error against the steady part is larger (same bounds).
  sim::sitl::Scenario sc = rectangle_scenario();
  sc.turbulence_w20_m_s = 2.0;
  const ShadowResult r = fly_shadow(sc);
  print("rectangle, steady wind + W20 2 m/s turbulence, default sensor noise", r);
  EXPECT_TRUE(r.summary.mission_finished);
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.att_max_deg, 3.0);
  EXPECT_LT(r.pos_rms_m, 2.0);
  EXPECT_LT(r.wind_max_err_m_s, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

TEST(EstimatorShadow, ThirtySecondsWithoutGpsDeadReckonsOnAirspeedAndWind) {
  // GPS samples dropped from 80 s to 110 s (during the loiter): the filter carries position on
  // airspeed, heading and the learnt wind, and takes GPS back with a reset.
  const ShadowResult r = fly_shadow(rectangle_scenario(), GpsOutage{80'000'000, 110'000'000});
  print("rectangle, steady wind, GPS lost 80-110 s", r);
  std::printf("  horizontal position error during the 30 s outage: %.2f m max\n",
              r.outage_max_pos_err_m);
  EXPECT_GT(r.outage_max_pos_err_m, 0.0);
  EXPECT_LT(r.outage_max_pos_err_m, 5.0);
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

// The seed sweep (not part of the suite; about 1 s of CPU per seed): the same shadow flight over
// seeds 1..10, one line per seed, and the bounds asserted on every seed. Run with
//   build/host/tests/scenario/estimator_shadow_test --gtest_also_run_disabled_tests
//     --gtest_filter='*SeedSweep*'   (one command line)
// (FWFAIL_SHADOW_SEEDS=first-last changes the range; FWFAIL_SHADOW_TURBULENCE=2 adds W20
// turbulence).
TEST(EstimatorShadow, DISABLED_SeedSweep) {
  unsigned first = 1, last = 10;
  if (const char* env = std::getenv("FWFAIL_SHADOW_SEEDS")) {
    ASSERT_EQ(std::sscanf(env, "%u-%u", &first, &last), 2)
        << "FWFAIL_SHADOW_SEEDS must be first-last, e.g. 1-10, not " << env;
    ASSERT_LE(first, last) << "FWFAIL_SHADOW_SEEDS: first > last";
  }
  double turbulence = 0.0;
  if (const char* env = std::getenv("FWFAIL_SHADOW_TURBULENCE")) turbulence = std::atof(env);
  double worst_rms = 0.0, worst_max = 0.0, worst_pos = 0.0, worst_wind = 0.0;
  std::printf(
      "seed  att_rms_deg  att_max_deg (at s)  att_max_10s_deg  pos_rms_m  wind_err_m_s  "
      "nees_att  nees_pos  resets  mag_rej  gps_rej\n");
  for (unsigned seed = first; seed <= last; ++seed) {
    sim::sitl::Scenario sc = rectangle_scenario();
    sc.seed = seed;
    sc.turbulence_w20_m_s = turbulence;
    const ShadowResult r = fly_shadow(sc);
    std::printf(
        "%4u  %11.3f  %11.3f (%5.1f)  %15.3f  %9.3f  %12.3f  %7.1f%%  %7.1f%%  %6u  %7u  %7u\n",
        seed, r.att_rms_deg, r.att_max_deg, r.att_max_at_s, r.att_max_flight_deg, r.pos_rms_m,
        r.wind_max_err_m_s, 100.0 * r.nees_att_inside, 100.0 * r.nees_pos_inside,
        r.status.filter_reset_count, r.status.mag.rejected,
        r.status.gps_pos.rejected + r.status.gps_vel.rejected);
    worst_rms = std::max(worst_rms, r.att_rms_deg);
    worst_max = std::max(worst_max, r.att_max_deg);
    worst_pos = std::max(worst_pos, r.pos_rms_m);
    worst_wind = std::max(worst_wind, r.wind_max_err_m_s);
    EXPECT_LT(r.att_rms_deg, 1.0) << "seed " << seed;
    EXPECT_LT(r.att_max_deg, 3.0) << "seed " << seed;
    EXPECT_LT(r.pos_rms_m, 2.0) << "seed " << seed;
    EXPECT_LT(r.wind_max_err_m_s, 1.0) << "seed " << seed;
    EXPECT_EQ(r.status.filter_reset_count, 0U) << "seed " << seed;
  }
  std::printf(
      "worst over seeds %u-%u: attitude %.3f deg RMS, %.3f deg max; position %.3f m RMS; "
      "wind %.3f m/s\n",
      first, last, worst_rms, worst_max, worst_pos, worst_wind);
}

TEST(EstimatorFlight, RectangleMissionFlownOnTheEstimate) {
  // The flight application's own estimator (Scenario::state_source Estimate): the controllers
  // fly on its output instead of the truth. Same mission, wind and seed as above.
  const sim::sitl::Scenario sc_truth = rectangle_scenario();
  sim::sitl::Scenario sc = sc_truth;
  sc.state_source = sim::sitl::StateSource::Estimate;
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission);
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  const fc::Ekf& ekf = app->app().estimator();
  double max_alt_after_climb = 0.0, att_sq = 0.0, pos_sq = 0.0;
  std::size_t n = 0;
  for (;;) {
    const sim::TruthState truth = run.truth();
    if (!run.step()) break;
    if (truth.time_us > 30'000'000)
      max_alt_after_climb = std::max(max_alt_after_climb, -run.truth().pos_ned.z());
    const fc::EkfOutput& out = ekf.output();
    if (!out.valid) continue;
    const double att =
        rotation_vector(truth.q_nb * out.q_nb.cast<double>().conjugate()).norm() * kRadToDeg;
    att_sq += att * att;
    pos_sq += (truth.pos_ned - out.pos_ned.cast<double>()).head<2>().squaredNorm();
    ++n;
  }
  const auto& s = run.summary();
  const double nd = static_cast<double>(std::max<std::size_t>(n, 1));
  std::printf(
      "flown on the estimate: %s after %.1f s, mission %s, max cross-track %.1f m, max altitude "
      "after the climb %.1f m; estimator attitude error %.3f deg RMS, position %.3f m RMS; "
      "resets %u\n",
      std::string(sim::sitl::to_string(s.end)).c_str(), s.duration_s,
      s.mission_finished ? "finished" : "not finished", s.max_cross_track_m, max_alt_after_climb,
      std::sqrt(att_sq / nd), std::sqrt(pos_sq / nd), ekf.status().filter_reset_count);
  EXPECT_TRUE(s.mission_finished);
  EXPECT_FALSE(s.crashed);
  EXPECT_EQ(s.faults, 0U);
  // The same flight on truth (the loiter after the rectangle is not on its legs, hence ~50 m).
  const ShadowResult on_truth = fly_shadow(sc_truth);
  std::printf("the same flight on truth: max cross-track %.1f m\n",
              on_truth.summary.max_cross_track_m);
  EXPECT_LT(s.max_cross_track_m, on_truth.summary.max_cross_track_m + 5.0);
  EXPECT_NEAR(max_alt_after_climb, 40.0, 5.0);
  EXPECT_LT(std::sqrt(att_sq / nd), 1.0);
  EXPECT_LT(std::sqrt(pos_sq / nd), 2.0);
  EXPECT_EQ(ekf.status().filter_reset_count, 0U);
}

TEST(EstimatorFlight, EstimateNeedsAGroundAlignment) {
  // The flight application estimates, but an in-air start leaves it no ground to align on.
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission, /*in_air=*/true);
  sim::sitl::Scenario sc = scenario::in_air(50.0, 15.0);
  sc.state_source = sim::sitl::StateSource::Estimate;
  try {
    sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
    ADD_FAILURE() << "an in-air start on the estimate was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("catapult"), std::string::npos) << e.what();
  }
  scenario::FixedCommands idle(fc::ActuatorCommands{});
  EXPECT_THROW(sim::sitl::SitlRunner(sc, sim::default_airframe(), idle, {}), std::invalid_argument);
}

}  // namespace
