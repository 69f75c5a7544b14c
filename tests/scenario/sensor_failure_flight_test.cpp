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
  /// The IMU checks: the bias-jump bound (fc::BiasShiftMonitor's derivation replayed on the
  /// estimate's own path since onset, 0 = not reached) per sensor, the distance flown by onset
  /// and the mission item then.
  std::uint64_t gyro_bias_bound_us = 0;
  std::uint64_t accel_bias_bound_us = 0;
  double onset_distance_m = 0.0;
  std::size_t onset_mission_index = 0;
};

/// The IMU's effects (FW_AF_MODE_GYRO / _ACC: 0 stuck, 1 bias jump) and the accelerometer's jump.
struct ImuEffect {
  float gyro_mode = 1.0F;
  float accel_mode = 1.0F;
  float accel_bias_m_s2 = 0.5F;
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
Flight fly(std::optional<fc::Sensor> sensor, std::uint64_t onset_us, std::uint64_t end_us,
           float gyro_bias_rad_s = 0.02F, const ImuEffect& imu = {}) {
  const auto mission = sim::sitl::rectangle_mission();
  fc::ParamStore params{fw::kParamTable};
  params.set_all(sim::sitl::sitl_param_overrides());
  EXPECT_EQ(params.set("FW_AF_SNS_EN", 1.0F), fc::ParamError::None);
  EXPECT_EQ(params.set("FW_AF_MODE_GYRO", 1.0F), fc::ParamError::None);  // bias jump
  EXPECT_EQ(params.set("FW_AF_GYRO_BIAS", gyro_bias_rad_s), fc::ParamError::None);
  EXPECT_EQ(params.set("FW_AF_MODE_GYRO", imu.gyro_mode), fc::ParamError::None);
  EXPECT_EQ(params.set("FW_AF_MODE_ACC", imu.accel_mode), fc::ParamError::None);
  EXPECT_EQ(params.set("FW_AF_ACC_BIAS", imu.accel_bias_m_s2), fc::ParamError::None);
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
    if (t > onset_us + 20'000'000)
      f.max_alt_err_m = std::max(f.max_alt_err_m, std::abs(alt - 40.0));
    if (app.app().sensor_monitors().airspeed_inhibit()) f.airspeed_dropped = true;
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
  f.faults = app.app().status().sensor_faults;
  f.mag_rejected = app.app().estimator().status().mag.rejected;
  f.mag_fused = app.app().estimator().status().mag.fused;
  f.end_x = run.truth().pos_ned.x();
  f.end_y = run.truth().pos_ned.y();
  f.end_z = run.truth().pos_ned.z();
  return f;
}

double s_of(std::uint64_t us) {
  return static_cast<double>(us) * 1e-6;
}

void expect_flies_on(const Flight& f, const char* what) {
  EXPECT_EQ(f.summary.end, sim::sitl::FlightEnd::DurationElapsed) << what << ": no crash";
  EXPECT_FALSE(f.summary.crashed) << what;
  EXPECT_EQ(f.summary.faults, 0U) << what;
}

constexpr std::uint64_t kOnsetUs = 35'000'000;  // level at 40 m on the rectangle

TEST(SensorFailureFlight, CleanFlightDetectsNothing) {
  const Flight f = fly(std::nullopt, kOnsetUs, 70'000'000);
  expect_flies_on(f, "clean");
  std::printf("clean: magnetometer %u fused, %u rejected\n", f.mag_fused, f.mag_rejected);
  EXPECT_EQ(f.mag_rejected, 0U);
  EXPECT_EQ(f.faults.airspeed_us, 0U);
  EXPECT_EQ(f.faults.baro_stuck_us, 0U);
  EXPECT_EQ(f.faults.gps_dead_reckoning_us, 0U);
  EXPECT_EQ(f.faults.gps_lost_us, 0U);
  EXPECT_EQ(f.faults.gyro_stuck_us, 0U);
  EXPECT_EQ(f.faults.accel_stuck_us, 0U);
  EXPECT_EQ(f.faults.gyro_bias_us, 0U);
  EXPECT_EQ(f.faults.accel_bias_us, 0U);
  EXPECT_LT(f.max_alt_err_m, 5.0);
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
}

// The gyro's bias jump at 0.02 rad/s per axis, the joint profile's default (0.05 rad/s crashes
// this airframe some 25 s after onset: shared/failure/failure_params.hpp).
TEST(SensorFailureFlight, MagOffsetAndGyroBiasJumpAreFlownThrough) {
  for (const fc::Sensor s : {fc::Sensor::Mag, fc::Sensor::Gyro}) {
    const Flight f = fly(s, kOnsetUs, kOnsetUs + 35'000'000, 0.02F);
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
    if (s == fc::Sensor::Mag) {
      EXPECT_GE(f.mag_rejected, 690U);
    } else {
      EXPECT_EQ(f.mag_rejected, 0U);
    }
    EXPECT_EQ(f.faults.gps_lost_us, 0U) << name;
  }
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

TEST(SensorFailureFlight, StuckGyroAndAccelerometerAreReportedStale) {
  // Bound: the first frozen sample is the onset tick's (it may still differ from the one
  // before); PX4's counter rises by 3 a repeated sample and the sensor is stale above 100, on the
  // 34th repeat: onset + 34 ticks = 136 ms.
  constexpr std::uint64_t kBound =
      kOnsetUs + fc::StaleSampleMonitor::samples_to_stale(fw::kImuStale) * kTickUs;
  // PX4 v1.10 reports the stale sensor and, with one IMU, flies on the frozen sample: for a gyro
  // that takes the rate loops' feedback, and the airframe is lost some 8 to 11 s later (seeds 1,
  // 2, 3, 11, 17), so this flight ends 3 s after onset; a frozen accelerometer is flown through.
  const Flight g = fly(fc::Sensor::Gyro, kOnsetUs, kOnsetUs + 3'000'000, 0.02F, {0.0F, 1.0F});
  const Flight a = fly(fc::Sensor::Accel, kOnsetUs, kOnsetUs + 20'000'000, 0.02F, {1.0F, 0.0F});
  std::printf(
      "gyro stuck at %.1f s: detected at %.3f s; accel stuck: detected at %.3f s "
      "(bound %.3f s); accel stuck lowest %.1f m\n",
      s_of(kOnsetUs), s_of(g.faults.gyro_stuck_us), s_of(a.faults.accel_stuck_us), s_of(kBound),
      a.min_alt_m);
  for (const auto& [f, at, what] : {std::tuple{&g, g.faults.gyro_stuck_us, "gyro stuck"},
                                    std::tuple{&a, a.faults.accel_stuck_us, "accel stuck"}}) {
    EXPECT_GT(at, kOnsetUs) << what;
    EXPECT_LE(at, kBound) << what;
    expect_flies_on(*f, what);
    expect_progress(*f, what);
  }
  EXPECT_EQ(g.faults.accel_stuck_us, 0U);
  EXPECT_EQ(a.faults.gyro_stuck_us, 0U);
  EXPECT_GT(a.min_alt_m, 30.0);
}

TEST(SensorFailureFlight, GyroAndAccelerometerBiasJumpsAreDetectedAndFlownThrough) {
  // Bound: fc::BiasShiftMonitor's, replayed on the estimate's own path since onset (BiasBound);
  // it holds whatever the estimator's tuning, which only sets how fast the estimate moves.
  const Flight g = fly(fc::Sensor::Gyro, kOnsetUs, kOnsetUs + 20'000'000, 0.02F);
  const Flight a = fly(fc::Sensor::Accel, kOnsetUs, kOnsetUs + 15'000'000, 0.02F);
  std::printf(
      "gyro bias 0.02 rad/s at %.1f s: detected at %.3f s (bound %.3f s), lowest %.1f m; accel "
      "bias 0.5 m/s^2: detected at %.3f s (bound %.3f s), lowest %.1f m\n",
      s_of(kOnsetUs), s_of(g.faults.gyro_bias_us), s_of(g.gyro_bias_bound_us), g.min_alt_m,
      s_of(a.faults.accel_bias_us), s_of(a.accel_bias_bound_us), a.min_alt_m);
  ASSERT_NE(g.gyro_bias_bound_us, 0U) << "the estimate moved enough for the bound";
  ASSERT_NE(a.accel_bias_bound_us, 0U);
  EXPECT_GT(g.faults.gyro_bias_us, kOnsetUs);
  EXPECT_LE(g.faults.gyro_bias_us, g.gyro_bias_bound_us);
  EXPECT_GT(a.faults.accel_bias_us, kOnsetUs);
  EXPECT_LE(a.faults.accel_bias_us, a.accel_bias_bound_us);
  // Attributed to its own sensor: neither flight reports the other's bias or a stale IMU.
  EXPECT_EQ(g.faults.accel_bias_us, 0U);
  EXPECT_EQ(a.faults.gyro_bias_us, 0U);
  EXPECT_EQ(g.faults.gyro_stuck_us + a.faults.accel_stuck_us, 0U);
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

}  // namespace
