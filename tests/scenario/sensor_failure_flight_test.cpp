// SPDX-License-Identifier: MIT
// Closed loop on the onboard estimator: one forced sensor failure per flight (the joint chain's
// sensor effects, FW_AF_SNS_EN = 1, replayed at a fixed time), detected within the bound its check
// derives (firmware/app/sensor_monitors.hpp) and flown through.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <tuple>

#include "scenario_fixture.hpp"
#include "sim/sitl/missions.hpp"

namespace {

constexpr std::uint64_t kSwitchOnUs = 5'000'000;  // on the climb-out; the chain replays from here
constexpr std::uint64_t kTickUs = 4000;

struct Flight {
  sim::sitl::FlightSummary summary{};
  fw::SensorFaults faults{};
  std::uint64_t onset_us = 0;
  /// The first time after onset the estimate's ground speed had moved 2 m/s, and the GPS
  /// height 3 m (the motions the stuck checks wait for), 0 = never.
  std::uint64_t ground_speed_moved_us = 0;
  std::uint64_t height_moved_us = 0;
  double max_alt_err_m = 0.0;     ///< |truth altitude - 40 m| after onset + 20 s (settled)
  double min_alt_m = 1e9;         ///< truth altitude after onset
  bool airspeed_dropped = false;  ///< the controllers' state had no airspeed after detection
  double end_x = 0.0, end_y = 0.0, end_z = 0.0;
  std::uint32_t mag_rejected = 0;  ///< magnetometer samples the estimator's gate refused
  std::uint32_t mag_fused = 0;
  /// The first time after onset the estimator's airspeed test ratio exceeded 1 (0 = never).
  std::uint64_t tas_over_us = 0;
  std::uint32_t pos_resets = 0;  ///< the estimator's GPS position resets after onset
  double max_alt_m = -1e9;       ///< truth altitude after onset
  /// The GPS-failure glide: its roll setpoint and the truth bank angle averaged over its last
  /// 4 s (rad), and the termination request.
  float glide_roll_sp_rad = 0.0F;
  double glide_bank_rad = 0.0;
  std::uint64_t termination_us = 0;
  /// The IMU checks: the bias-jump bound (fc::BiasShiftMonitor's derivation replayed on the
  /// estimate's own path since onset, 0 = not reached) per sensor, the distance flown by onset
  /// and the mission item then.
  std::uint64_t gyro_bias_bound_us = 0;
  std::uint64_t accel_bias_bound_us = 0;
  double onset_distance_m = 0.0;
  std::size_t onset_mission_index = 0;
  /// The estimator's height source (EKF2's height timeout): its switches and height resets over
  /// the flight.
  std::uint32_t hgt_switches = 0;
  std::uint32_t hgt_resets = 0;
  fw::ImuVote imu{};  ///< the IMU voters at the end
};

/// fc::BiasShiftMonitor's bound, replayed on one bias estimate from onset: x0 the estimate and
/// c0 = |reference - x0| per axis at onset, M the largest |x - x0| since, decay = (1 - a)^n.
struct BiasBound {
  Eigen::Vector3f x0 = Eigen::Vector3f::Zero();
  Eigen::Vector3f c0 = Eigen::Vector3f::Zero();
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  double decay = 1.0;
  bool started = false;
  /// True once the bound says the check must have fired.
  bool step(const fc::BiasShiftMonitor& mon, const Eigen::Vector3f& x) {
    if (!started) {
      x0 = x;
      for (unsigned k = 0; k < 3; ++k) c0[k] = std::abs(mon.reference(k) - x[k]);
      started = true;
      return false;
    }
    decay *= 1.0 - static_cast<double>(mon.weight(4000));
    bool due = false;
    for (int k = 0; k < 3; ++k) {
      const double dx = std::abs(static_cast<double>(x[k] - x0[k]));
      m[k] = std::max(m[k], dx);
      const double lag = (1.0 - decay) * m[k] + decay * static_cast<double>(c0[k]);
      due = due || dx - lag > static_cast<double>(mon.config().threshold);
    }
    return due;
  }
};

/// The rectangle at 40 m in a steady 3.6 m/s wind, on the estimator; `sensor` fails (its joint
/// state alone) at `onset_us` for the rest of the flight, which ends at `end_us`.
double s_of(std::uint64_t us) {
  return static_cast<double>(us) * 1e-6;
}

struct Options {
  float gyro_bias_rad_s = 0.02F;  ///< FW_AF_GYRO_BIAS
  float accel_bias_m_s2 = 0.5F;   ///< FW_AF_ACC_BIAS
  int effect = -1;                ///< FW_AF_MODE_<SNS> of `sensor` (-1: its default)
  float gpsf_roll_deg = 15.0F;    ///< NAV_GPSF_R
  float gpsf_lt_s = 0.0F;         ///< NAV_GPSF_LT
};
Flight fly(std::optional<fc::Sensor> sensor, std::uint64_t onset_us, std::uint64_t end_us,
           const Options& opt = {}) {
  const auto mission = sim::sitl::rectangle_mission();
  fc::ParamStore params{fw::kParamTable};
  params.set_all(sim::sitl::sitl_param_overrides());
  EXPECT_EQ(params.set("FW_AF_SNS_EN", 1.0F), fc::ParamError::None);
  EXPECT_EQ(params.set("FW_AF_MODE_GYRO", 1.0F), fc::ParamError::None);  // bias jump
  EXPECT_EQ(params.set("FW_AF_GYRO_BIAS", opt.gyro_bias_rad_s), fc::ParamError::None);
  EXPECT_EQ(params.set("NAV_GPSF_R", opt.gpsf_roll_deg), fc::ParamError::None);
  EXPECT_EQ(params.set("NAV_GPSF_LT", opt.gpsf_lt_s), fc::ParamError::None);
  if (sensor && opt.effect >= 0) {
    char name[24];
    std::snprintf(name, sizeof name, "FW_AF_MODE_%s",
                  fc::kSensorNames[fc::index_of(*sensor)].data());
    EXPECT_EQ(params.set(name, static_cast<float>(opt.effect)), fc::ParamError::None) << name;
  }
  EXPECT_EQ(params.set("FW_AF_ACC_BIAS", opt.accel_bias_m_s2), fc::ParamError::None);
  sim::sitl::FlightAppAutopilot app(params, mission);
  EXPECT_TRUE(app.app().failure().joint());
  std::array<fc::FailureTimelineEntry, 1> timeline{};
  if (sensor) {
    const auto state = app.app().failure().joint_table().find(fc::bit_of_sensor(*sensor));
    EXPECT_TRUE(state.has_value());
    timeline[0] = {onset_us - kSwitchOnUs, state.value_or(0)};
    EXPECT_EQ(app.app().set_failure_replay(timeline), fc::TimelineError::None);
  }
  sim::sitl::Scenario sc;
  sc.seed = 11;
  sc.duration_s = static_cast<double>(end_us) * 1e-6;
  sc.wind_ned = {2.0, -3.0, 0.0};
  sc.stop_when_mission_finished = false;
  sc.state_source = sim::sitl::StateSource::Estimate;
  if (sensor) sc.failure_switch = {{kSwitchOnUs, 3'600'000'000ULL}};
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), app, mission);

  Flight f;
  f.onset_us = onset_us;
  float gs_lo = 1e9F, gs_hi = -1e9F;
  double h_lo = 1e9, h_hi = -1e9;
  bool seen_onset = false;
  double glide_bank_sum = 0.0;
  int glide_bank_n = 0;
  BiasBound gyro_bound, accel_bound;
  while (run.step()) {
    const std::uint64_t t = run.now_us();
    if (t < onset_us) continue;
    const fc::EkfOutput& e = app.app().estimator().output();
    const float gs = std::hypot(e.vel_ned.x(), e.vel_ned.y());
    gs_lo = std::min(gs_lo, gs);
    gs_hi = std::max(gs_hi, gs);
    if (f.ground_speed_moved_us == 0 && gs_hi - gs_lo >= 2.0F) f.ground_speed_moved_us = t;
    const double gps_h = -run.sensors().gps_pos_ned.z();
    h_lo = std::min(h_lo, gps_h);
    h_hi = std::max(h_hi, gps_h);
    if (f.height_moved_us == 0 && h_hi - h_lo >= 3.0) f.height_moved_us = t;
    const double alt = -run.truth().pos_ned.z();
    f.min_alt_m = std::min(f.min_alt_m, alt);
    f.max_alt_m = std::max(f.max_alt_m, alt);
    const fc::EkfStatus& st = app.app().estimator().status();
    if (f.tas_over_us == 0 && st.tas_test_ratio > 1.0F) f.tas_over_us = t;
    if (!seen_onset) f.pos_resets = st.pos_reset_count;
    seen_onset = true;
    if (t > onset_us + 20'000'000)
      f.max_alt_err_m = std::max(f.max_alt_err_m, std::abs(alt - 40.0));
    if (app.app().sensor_monitors().airspeed_inhibit()) f.airspeed_dropped = true;
    if (app.app().sensor_monitors().gps_failed()) {
      f.glide_roll_sp_rad = app.app().status().attitude_sp.roll_sp_rad;
      if (t + 4'000'000 > end_us) {
        glide_bank_sum += scenario::roll_of(run.truth().q_nb);
        ++glide_bank_n;
      }
    }
    // The IMU checks' bounds and the progress since onset.
    if (!gyro_bound.started) {
      f.onset_distance_m = run.summary().distance_m;
      f.onset_mission_index = run.summary().mission_index;
    }
    const fw::SensorMonitors& mon = app.app().sensor_monitors();
    const fc::ekf::State& x = app.app().estimator().state();
    if (gyro_bound.step(mon.gyro_bias_monitor(), x.gyro_bias_rad_s) && f.gyro_bias_bound_us == 0)
      f.gyro_bias_bound_us = t;
    if (accel_bound.step(mon.accel_bias_monitor(), x.accel_bias_m_s2) && f.accel_bias_bound_us == 0)
      f.accel_bias_bound_us = t;
  }
  f.summary = run.summary();
  f.glide_bank_rad = glide_bank_n > 0 ? glide_bank_sum / glide_bank_n : 0.0;
  f.termination_us = app.app().status().gps_failure_termination_us;
  f.faults = app.app().status().sensor_faults;
  f.imu = app.app().imu_vote();
  f.mag_rejected = app.app().estimator().status().mag.rejected;
  f.mag_fused = app.app().estimator().status().mag.fused;
  f.pos_resets = app.app().estimator().status().pos_reset_count - f.pos_resets;
  f.hgt_switches = app.app().estimator().status().hgt_source_switch_count;
  f.hgt_resets = app.app().estimator().status().hgt_reset_count;
  f.end_x = run.truth().pos_ned.x();
  f.end_y = run.truth().pos_ned.y();
  f.end_z = run.truth().pos_ned.z();
  return f;
}

void expect_flies_on(const Flight& f, const char* what) {
  EXPECT_EQ(f.summary.end, sim::sitl::FlightEnd::DurationElapsed) << what << ": no crash";
  EXPECT_FALSE(f.summary.crashed) << what;
  EXPECT_EQ(f.summary.faults, 0U) << what;
}

constexpr std::uint64_t kOnsetUs = 35'000'000;   // level at 40 m on the rectangle
constexpr std::uint64_t kGpsPeriodUs = 200'000;  // 5 Hz
// The estimator fuses at its delayed horizon, the longest sensor delay (SITL's GPS latency,
// 100 ms) behind the newest IMU sample: a GPS sample (stamped that much earlier) is fused on
// arrival, a magnetometer sample (no delay) 100 ms after it.
constexpr std::uint64_t kHorizonUs = 100'000;
constexpr std::uint64_t kMagPeriodUs = 50'000;  // 20 Hz

TEST(SensorFailureFlight, CleanFlightDetectsNothing) {
  const Flight f = fly(std::nullopt, kOnsetUs, 70'000'000);
  expect_flies_on(f, "clean");
  std::printf("clean: magnetometer %u fused, %u rejected\n", f.mag_fused, f.mag_rejected);
  EXPECT_EQ(f.mag_rejected, 0U);
  EXPECT_EQ(f.faults.airspeed_us, 0U);
  EXPECT_EQ(f.faults.baro_stuck_us, 0U);
  EXPECT_EQ(f.faults.gps_dead_reckoning_us, 0U);
  EXPECT_EQ(f.faults.gps_lost_us, 0U);
  EXPECT_EQ(f.faults.gps_pos_rejected_us, 0U);
  EXPECT_EQ(f.faults.gps_pos_reset_us, 0U);
  EXPECT_EQ(f.faults.mag_rejected_us, 0U);
  EXPECT_EQ(f.faults.baro_drift_us, 0U);
  EXPECT_EQ(f.faults.gyro_stuck_us, 0U);
  EXPECT_EQ(f.faults.accel_stuck_us, 0U);
  EXPECT_EQ(f.faults.gyro_bias_us, 0U);
  EXPECT_EQ(f.faults.accel_bias_us, 0U);
  EXPECT_LT(f.max_alt_err_m, 5.0);
  EXPECT_EQ(f.hgt_switches, 0U) << "the estimator's height source stays the barometer";
  EXPECT_EQ(f.hgt_resets, 0U);
  std::printf("clean: max cross-track %.1f m, altitude error %.1f m\n", f.summary.max_cross_track_m,
              f.max_alt_err_m);
}

TEST(SensorFailureFlight, GpsLossIsDeadReckonedThenTheGpsFailureGlideFlies) {
  // Bound: the last sample at most one GPS period (0.2 s) before onset; dead reckoning 1 s after
  // it, the position invalid 5 s later (COM_POS_FS_DELAY).
  const Flight f = fly(fc::Sensor::Gps, kOnsetUs, kOnsetUs + 14'000'000);
  std::printf(
      "GPS loss at %.1f s: dead reckoning at %.3f s, position lost at %.3f s, lowest %.1f m\n",
      s_of(f.onset_us), s_of(f.faults.gps_dead_reckoning_us), s_of(f.faults.gps_lost_us),
      f.min_alt_m);
  EXPECT_GE(f.faults.gps_dead_reckoning_us, kOnsetUs + 800'000);
  EXPECT_LE(f.faults.gps_dead_reckoning_us, kOnsetUs + 1'000'000 + kTickUs);
  EXPECT_GE(f.faults.gps_lost_us, kOnsetUs + 5'800'000);
  EXPECT_LE(f.faults.gps_lost_us, kOnsetUs + 6'000'000 + kTickUs);
  expect_flies_on(f, "GPS loss");
  // The glide (thrust 0) descends: 8 s of it from 40 m leave height to spare.
  EXPECT_GT(f.min_alt_m, 10.0);
  EXPECT_LT(f.min_alt_m, 38.0) << "the glide descends";
}

TEST(SensorFailureFlight, AChangedNavGpsfRIsFlownAndNavGpsfLtOnlyRequestsTermination) {
  // NAV_GPSF_R 25 deg instead of 15; NAV_GPSF_LT 3 s: the request 3 s into the glide, ignored.
  const Flight dflt = fly(fc::Sensor::Gps, kOnsetUs, kOnsetUs + 14'000'000);
  const Flight f = fly(fc::Sensor::Gps, kOnsetUs, kOnsetUs + 14'000'000,
                       {.gpsf_roll_deg = 25.0F, .gpsf_lt_s = 3.0F});
  constexpr double kDeg = 3.14159265358979 / 180.0;
  std::printf(
      "GPS-failure glide: NAV_GPSF_R 15 banks %.1f deg, 25 banks %.1f deg; termination request "
      "at %.3f s (position lost at %.3f s)\n",
      dflt.glide_bank_rad / kDeg, f.glide_bank_rad / kDeg, s_of(f.termination_us),
      s_of(f.faults.gps_lost_us));
  EXPECT_NEAR(dflt.glide_roll_sp_rad, 15.0 * kDeg, 1e-4);
  EXPECT_NEAR(f.glide_roll_sp_rad, 25.0 * kDeg, 1e-4);
  // The bank flown follows the setpoint (the sign is the setpoint's: right wing down).
  EXPECT_NEAR(dflt.glide_bank_rad, 15.0 * kDeg, 4.0 * kDeg);
  EXPECT_NEAR(f.glide_bank_rad, 25.0 * kDeg, 4.0 * kDeg);
  EXPECT_EQ(dflt.termination_us, 0U) << "NAV_GPSF_LT 0: never";
  ASSERT_NE(f.faults.gps_lost_us, 0U);
  EXPECT_GE(f.termination_us, f.faults.gps_lost_us + 3'000'000);
  EXPECT_LE(f.termination_us, f.faults.gps_lost_us + 3'000'000 + kTickUs);
  expect_flies_on(f, "NAV_GPSF_R 25");
}

TEST(SensorFailureFlight, BlockedPitotIsDetectedAndTheFlightGoesOnWithoutAirspeed) {
  const Flight f = fly(fc::Sensor::Airspeed, kOnsetUs, kOnsetUs + 35'000'000);
  ASSERT_NE(f.ground_speed_moved_us, 0U)
      << "the rectangle's turns in the wind move the ground speed";
  // Bound: max(2 s, the time the ground speed took to move 2 m/s) + one tick.
  const std::uint64_t bound = std::max(kOnsetUs + 2'000'000, f.ground_speed_moved_us) + kTickUs;
  std::printf(
      "pitot blocked at %.1f s: detected at %.3f s (bound %.3f s), %s; altitude error %.1f m\n",
      s_of(f.onset_us), s_of(f.faults.airspeed_us), s_of(bound),
      f.faults.airspeed == fc::AirspeedFault::Stuck ? "stuck" : "test ratio", f.max_alt_err_m);
  EXPECT_GE(f.faults.airspeed_us, kOnsetUs);
  EXPECT_LE(f.faults.airspeed_us, bound);
  EXPECT_TRUE(f.airspeed_dropped);
  expect_flies_on(f, "pitot blocked");
  EXPECT_LT(f.max_alt_err_m, 10.0);
}

TEST(SensorFailureFlight, StuckBaroIsDetected) {
  // Level at 40 m: the GPS height's noise (0.75 m, 1 sigma) and the height the frozen baro lets
  // the estimate lose move the GPS height by the 3 m the check waits for.
  const Flight f = fly(fc::Sensor::Baro, kOnsetUs, kOnsetUs + 35'000'000);
  ASSERT_NE(f.height_moved_us, 0U);
  // Bound: max(2 s, the time the GPS height took to move 3 m) + one tick (and one of slack: the
  // test reads the simulator's GPS sample after the physics step, the app before its tick).
  const std::uint64_t bound = std::max(kOnsetUs + 2'000'000, f.height_moved_us) + 2 * kTickUs;
  std::printf("baro stuck at %.1f s: detected at %.3f s (bound %.3f s); altitude error %.1f m\n",
              s_of(f.onset_us), s_of(f.faults.baro_stuck_us), s_of(bound), f.max_alt_err_m);
  EXPECT_GE(f.faults.baro_stuck_us, kOnsetUs);
  EXPECT_LE(f.faults.baro_stuck_us, bound);
  expect_flies_on(f, "baro stuck");
  EXPECT_LT(f.max_alt_err_m, 10.0);
  // Frozen at the height the aircraft holds, the barometer passes the estimator's gate, so EKF2's
  // height timeout (5 s of refused height) never comes: the barometer stays the height source.
  EXPECT_EQ(f.hgt_switches, 0U);
  EXPECT_EQ(f.hgt_resets, 0U);
}

// The gyro's bias jump at 0.02 rad/s per axis, the joint profile's default (0.05 rad/s crashes
// this airframe some 25 s after onset: shared/failure/failure_params.hpp).
TEST(SensorFailureFlight, MagOffsetAndGyroBiasJumpAreFlownThrough) {
  for (const fc::Sensor s : {fc::Sensor::Mag, fc::Sensor::Gyro}) {
    const Flight f = fly(s, kOnsetUs, kOnsetUs + 35'000'000);
    const char* name = fc::kSensorNames[fc::index_of(s)].data();
    std::printf(
        "%s failed at %.1f s: max cross-track %.1f m, altitude error %.1f m; magnetometer %u "
        "fused, %u rejected\n",
        name, s_of(f.onset_us), f.summary.max_cross_track_m, f.max_alt_err_m, f.mag_fused,
        f.mag_rejected);
    expect_flies_on(f, name);
    EXPECT_LT(f.max_alt_err_m, 10.0) << name;
    // The magnetometer's detector is the estimator's innovation gate: an offset of 0.3 gauss
    // per axis is refused from its first sample (20 Hz for 35 s: 700 samples), so the heading
    // rests on the GPS and the path is the clean one.
    // Detected (kMagRejected) 1 s after the last fused sample: the last one to arrive before
    // onset (at most one magnetometer period before it), fused kHorizonUs after arrival, + the
    // scheduler's deferral (x and y, then z in the next group) and one update, 3 ticks.
    if (s == fc::Sensor::Mag) {
      EXPECT_GE(f.mag_rejected, 690U);
      const std::uint64_t lo = kOnsetUs - kMagPeriodUs + kHorizonUs + 1'000'000;
      const std::uint64_t hi = kOnsetUs + kHorizonUs + 3 * kTickUs + 1'000'000;
      std::printf("MAG offset at %.1f s: detected at %.3f s (bounds %.3f - %.3f s)\n",
                  s_of(f.onset_us), s_of(f.faults.mag_rejected_us), s_of(lo), s_of(hi));
      EXPECT_GE(f.faults.mag_rejected_us, lo);
      EXPECT_LE(f.faults.mag_rejected_us, hi);
    } else {
      EXPECT_EQ(f.mag_rejected, 0U);
      EXPECT_EQ(f.faults.mag_rejected_us, 0U);
    }
    EXPECT_EQ(f.faults.gps_lost_us, 0U) << name;
  }
}

TEST(SensorFailureFlight, GpsJumpIsRefusedThenTheEstimatorResetsToItAndTheFlightGoesOn) {
  // FW_AF_GPS_JUMP 50 m north and east. Bounds: the last fused position is the sample before
  // onset (at most one GPS period before it), fused on arrival (kHorizonUs); + the
  // scheduler's deferral (the position half is the group after the velocity) and one update,
  // 3 ticks. Refused (kGpsPosRejected) 1 s after it; the velocity still fuses, so EKF2 resets
  // the position to GPS after 2 x 7 s without position fusion, at the first sample after that.
  const Flight f = fly(fc::Sensor::Gps, kOnsetUs, kOnsetUs + 25'000'000, {.effect = 1});
  const std::uint64_t fused_lo = kOnsetUs - kGpsPeriodUs;
  const std::uint64_t fused_hi = kOnsetUs + 3 * kTickUs;
  std::printf(
      "GPS jump at %.1f s: refused at %.3f s (bounds %.3f - %.3f s), position reset at %.3f s "
      "(bounds %.3f - %.3f s); max cross-track %.1f m\n",
      s_of(f.onset_us), s_of(f.faults.gps_pos_rejected_us), s_of(fused_lo + 1'000'000),
      s_of(fused_hi + 1'000'000), s_of(f.faults.gps_pos_reset_us), s_of(fused_lo + 14'000'000),
      s_of(fused_hi + 14'000'000 + kGpsPeriodUs), f.summary.max_cross_track_m);
  EXPECT_GE(f.faults.gps_pos_rejected_us, fused_lo + 1'000'000);
  EXPECT_LE(f.faults.gps_pos_rejected_us, fused_hi + 1'000'000);
  EXPECT_GE(f.faults.gps_pos_reset_us, fused_lo + 14'000'000);
  EXPECT_LE(f.faults.gps_pos_reset_us, fused_hi + 14'000'000 + kGpsPeriodUs);
  EXPECT_EQ(f.pos_resets, 1U) << "one reset: the estimate then agrees with the jumped GPS";
  EXPECT_EQ(f.faults.gps_dead_reckoning_us, 0U);
  EXPECT_EQ(f.faults.gps_lost_us, 0U);
  expect_flies_on(f, "GPS jump");
  EXPECT_LT(f.max_alt_err_m, 5.0);
}

TEST(SensorFailureFlight, AirspeedDriftFailsTheInnovationTestAndTheFlightGoesOnWithoutAirspeed) {
  // FW_AF_ARSP_DRIFT 0.5 m/s/s. The test ratio is |innovation| / (EKF2_TAS_GATE sqrt(S)) with
  // S >= EKF2_EAS_NOISE^2, so it reaches 1 no sooner than the drift reaches 3 x 1.4 = 4.2 m/s,
  // 8.4 s after onset; the wind states absorb part of the drift and S exceeds the noise, so we
  // allow the drift twice that. Then COM_TAS_FS_T1 (3 s) above 1, and one tick.
  constexpr double kRate = 0.5, kGate = 3.0, kNoise = 1.4, kT1 = 3.0;
  const auto at = [](double s) { return kOnsetUs + static_cast<std::uint64_t>(s * 1e6); };
  const std::uint64_t lo = at(kGate * kNoise / kRate + kT1);
  const std::uint64_t hi = at(2.0 * kGate * kNoise / kRate + kT1) + kTickUs;
  const Flight f = fly(fc::Sensor::Airspeed, kOnsetUs, kOnsetUs + 35'000'000, {.effect = 1});
  std::printf(
      "airspeed drift at %.1f s: test ratio over 1 at %.3f s, detected at %.3f s (bounds %.3f - "
      "%.3f s), %s; altitude error %.1f m\n",
      s_of(f.onset_us), s_of(f.tas_over_us), s_of(f.faults.airspeed_us), s_of(lo), s_of(hi),
      f.faults.airspeed == fc::AirspeedFault::Innovation ? "test ratio" : "stuck", f.max_alt_err_m);
  EXPECT_EQ(f.faults.airspeed, fc::AirspeedFault::Innovation);
  EXPECT_GE(f.faults.airspeed_us, lo);
  EXPECT_LE(f.faults.airspeed_us, hi);
  // The monitor's own rule: 3 s after the ratio first went over 1 (later if it dipped).
  EXPECT_GE(f.faults.airspeed_us, f.tas_over_us + 3'000'000);
  EXPECT_TRUE(f.airspeed_dropped);
  expect_flies_on(f, "airspeed drift");
  EXPECT_LT(f.max_alt_err_m, 10.0);
}

TEST(SensorFailureFlight, BaroDriftIsFoundAgainstTheGpsHeightAndTheFlightGoesOn) {
  // FW_AF_BARO_DRIFT 0.5 m/s, either sign. The residual of baro - GPS height (offset learned
  // with tau = 100 s) is r tau (1 - exp(-t / tau)), past the limit L = EKF2_BARO_GATE x
  // sqrt(EKF2_BARO_NOISE^2 + 0.75^2) = 10.68 m at t = -tau ln(1 - L / (r tau)) = 24.0 s; the GPS
  // height's noise (0.75 m) moves that by 3 sigma either way (L -+ 2.25 m: 18.5 s to 29.9 s);
  // then 1 s over the limit and one GPS period.
  const fc::BaroDriftConfig c = fw::kBaroDrift;
  const double r = 0.5, tau = static_cast<double>(c.offset_tau_s),
               limit = static_cast<double>(c.limit_m());
  const auto crossing = [&](double l) {
    return kOnsetUs + static_cast<std::uint64_t>(-tau * std::log(1.0 - l / (r * tau)) * 1e6);
  };
  const std::uint64_t lo = crossing(limit - 2.25) + c.time_us;
  const std::uint64_t hi = crossing(limit + 2.25) + c.time_us + kGpsPeriodUs;
  const Flight f = fly(fc::Sensor::Baro, kOnsetUs, kOnsetUs + 35'000'000, {.effect = 1});
  std::printf(
      "baro drift at %.1f s: detected at %.3f s (bounds %.3f - %.3f s, %.3f s without noise); "
      "truth altitude %.1f - %.1f m\n",
      s_of(f.onset_us), s_of(f.faults.baro_drift_us), s_of(lo), s_of(hi),
      s_of(crossing(limit) + c.time_us), f.min_alt_m, f.max_alt_m);
  EXPECT_GE(f.faults.baro_drift_us, lo);
  EXPECT_LE(f.faults.baro_drift_us, hi);
  EXPECT_EQ(f.faults.baro_stuck_us, 0U);
  expect_flies_on(f, "baro drift");
  // PX4 v1.10's answer, EKF2's height timeout, does not come (see firmware/app/README.md): the
  // estimate follows the barometer within its gate, none of its samples is refused, and the
  // height source stays the barometer. So the aircraft holds 40 m on it and its true height moves
  // by the drift, 0.5 m/s x 35 s.
  EXPECT_EQ(f.hgt_switches, 0U);
  EXPECT_EQ(f.hgt_resets, 0U);
  const double moved = std::max(f.max_alt_m - 40.0, 40.0 - f.min_alt_m);
  EXPECT_GT(moved, 0.5 * r * 35.0);
  EXPECT_LT(moved, r * 35.0 + 5.0);
}

// The IMU: a stuck gyro or accelerometer (PX4 v1.10's stale-data rule) and a bias jump of
// either (the estimator's bias estimate leaving its slow reference), each from its onset.

void expect_progress(const Flight& f, const char* what) {
  // The mission goes on: 8 m/s over the ground at least since onset (cruise is 15 m/s in a
  // 3.6 m/s wind), the waypoints advancing.
  const double flown_s = f.summary.duration_s - s_of(f.onset_us);
  EXPECT_GT(f.summary.distance_m - f.onset_distance_m, 8.0 * flown_s) << what;
  std::printf("%s: %.0f m flown in %.1f s since onset, mission item %zu -> %zu\n", what,
              f.summary.distance_m - f.onset_distance_m, flown_s, f.onset_mission_index,
              f.summary.mission_index);
}

TEST(SensorFailureFlight, StuckGyroAndAccelerometerFailOverToTheSecondImuAndTheFlightGoesOn) {
  // Bound: the first frozen sample is the onset tick's (it may still differ from the one
  // before); PX4's counter rises by 3 a repeated sample and the sensor is stale above 100, on the
  // 34th repeat: onset + 34 ticks = 136 ms. The voter fails over to IMU 1 on that tick.
  constexpr std::uint64_t kBound =
      kOnsetUs + fc::StaleSampleMonitor::samples_to_stale(fw::kImuStale) * kTickUs;
  // With one IMU a frozen gyro takes the rate loops' feedback and the airframe was lost some 8
  // to 11 s later (seeds 1, 2, 3, 11, 17); with the second IMU both are flown for 60 s.
  constexpr std::uint64_t kFlownUs = 60'000'000;
  const Flight g = fly(fc::Sensor::Gyro, kOnsetUs, kOnsetUs + kFlownUs, {.effect = 0});
  const Flight a = fly(fc::Sensor::Accel, kOnsetUs, kOnsetUs + kFlownUs, {.effect = 0});
  std::printf(
      "gyro stuck at %.1f s: detected at %.3f s, failover at %.3f s, lowest %.1f m, altitude "
      "error %.2f m; accel stuck: detected at %.3f s, failover at %.3f s, lowest %.1f m, "
      "altitude error %.2f m (bound %.3f s)\n",
      s_of(kOnsetUs), s_of(g.faults.gyro_stuck_us), s_of(g.imu.failover_us), g.min_alt_m,
      g.max_alt_err_m, s_of(a.faults.accel_stuck_us), s_of(a.imu.failover_us), a.min_alt_m,
      a.max_alt_err_m, s_of(kBound));
  for (const auto& [f, at, what] : {std::tuple{&g, g.faults.gyro_stuck_us, "gyro stuck"},
                                    std::tuple{&a, a.faults.accel_stuck_us, "accel stuck"}}) {
    EXPECT_GT(at, kOnsetUs) << what;
    EXPECT_LE(at, kBound) << what;
    // One failover, on the detection's tick, never back; the estimator's biases reset once.
    EXPECT_EQ(f->imu.failovers, 1U) << what;
    EXPECT_EQ(f->imu.failover_us, at) << what;
    EXPECT_FALSE(f->imu.all_failed) << what;
    EXPECT_EQ(f->imu.bias_resets, 1U) << what;
    expect_flies_on(*f, what);
    expect_progress(*f, what);
    EXPECT_GT(f->min_alt_m, 30.0) << what;
    EXPECT_LT(f->max_alt_err_m, 5.0) << what;
  }
  // The failed chip's sensor alone moves: the gyro to IMU 1 with the accelerometer kept on IMU 0,
  // and the other way round.
  EXPECT_EQ(g.imu.gyro, 1U);
  EXPECT_EQ(g.imu.accel, 0U);
  EXPECT_EQ(a.imu.gyro, 0U);
  EXPECT_EQ(a.imu.accel, 1U);
  EXPECT_EQ(g.faults.accel_stuck_us, 0U);
  EXPECT_EQ(a.faults.gyro_stuck_us, 0U);
}

TEST(SensorFailureFlight, GyroAndAccelerometerBiasJumpsAreDetectedAndFlownThrough) {
  // Bound: fc::BiasShiftMonitor's, replayed on the estimate's own path since onset (BiasBound);
  // it holds whatever the estimator's tuning, which only sets how fast the estimate moves.
  const Flight g = fly(fc::Sensor::Gyro, kOnsetUs, kOnsetUs + 20'000'000);
  const Flight a = fly(fc::Sensor::Accel, kOnsetUs, kOnsetUs + 15'000'000);
  std::printf(
      "gyro bias 0.02 rad/s at %.1f s: detected at %.3f s (bound %.3f s), lowest %.1f m; accel "
      "bias 0.5 m/s^2: detected at %.3f s (bound %.3f s), lowest %.1f m\n",
      s_of(kOnsetUs), s_of(g.faults.gyro_bias_us), s_of(g.gyro_bias_bound_us), g.min_alt_m,
      s_of(a.faults.accel_bias_us), s_of(a.accel_bias_bound_us + fw::kAccelBiasConfirmUs),
      a.min_alt_m);
  ASSERT_NE(g.gyro_bias_bound_us, 0U) << "the estimate moved enough for the bound";
  ASSERT_NE(a.accel_bias_bound_us, 0U);
  EXPECT_GT(g.faults.gyro_bias_us, kOnsetUs);
  EXPECT_LE(g.faults.gyro_bias_us, g.gyro_bias_bound_us);
  EXPECT_GT(a.faults.accel_bias_us, kOnsetUs);
  // The accelerometer's is declared kAccelBiasConfirmUs after its shift (the gyro's not shifting).
  EXPECT_LE(a.faults.accel_bias_us, a.accel_bias_bound_us + fw::kAccelBiasConfirmUs + kTickUs);
  // Attributed to its own sensor: neither flight reports the other's bias or a stale IMU.
  EXPECT_EQ(g.faults.accel_bias_us, 0U);
  EXPECT_EQ(a.faults.gyro_bias_us, 0U);
  EXPECT_EQ(g.faults.gyro_stuck_us + a.faults.accel_stuck_us, 0U);
  // PX4's voter has no rule for a bias jump: IMU 0 stays selected.
  EXPECT_EQ(g.imu.failovers + a.imu.failovers, 0U);
  expect_flies_on(g, "gyro bias");
  expect_flies_on(a, "accel bias");
  expect_progress(g, "gyro bias");
  expect_progress(a, "accel bias");
  EXPECT_GT(g.min_alt_m, 30.0);
  EXPECT_GT(a.min_alt_m, 30.0);
}

TEST(SensorFailureFlight, SameSeedSameFlight) {
  const Flight a = fly(fc::Sensor::Airspeed, kOnsetUs, kOnsetUs + 10'000'000);
  const Flight b = fly(fc::Sensor::Airspeed, kOnsetUs, kOnsetUs + 10'000'000);
  EXPECT_EQ(a.faults.airspeed_us, b.faults.airspeed_us);
  EXPECT_EQ(a.end_x, b.end_x);
  EXPECT_EQ(a.end_y, b.end_y);
  EXPECT_EQ(a.end_z, b.end_z);
  EXPECT_EQ(a.summary.physics_steps, b.summary.physics_steps);
}

TEST(SensorFailureFlight, SameSeedSameFailover) {
  // The second IMU's stream is seeded: a failover to it flies the same bytes twice.
  const Flight a = fly(fc::Sensor::Gyro, kOnsetUs, kOnsetUs + 5'000'000, {.effect = 0});
  const Flight b = fly(fc::Sensor::Gyro, kOnsetUs, kOnsetUs + 5'000'000, {.effect = 0});
  ASSERT_EQ(a.imu.failovers, 1U);
  EXPECT_EQ(a.imu.failover_us, b.imu.failover_us);
  EXPECT_EQ(a.end_x, b.end_x);
  EXPECT_EQ(a.end_y, b.end_y);
  EXPECT_EQ(a.end_z, b.end_z);
}

}  // namespace
