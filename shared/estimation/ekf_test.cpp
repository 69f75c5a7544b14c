// SPDX-License-Identifier: MIT
// The filter as a whole on exact synthetic sensors: configuration refusals, ground alignment,
// the delayed horizon, convergence with wind, rejection of non-finite samples of every type,
// the reset of a diverged filter and the reset after persistently rejected GPS.
#include "shared/estimation/ekf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "shared/estimation/testing/synthetic_flight.hpp"

namespace {

using fc::testing::sim_config;
using fc::testing::SyntheticFlight;
using fc::testing::turning_flight;

constexpr float kDeg = 3.14159265F / 180.0F;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(Ekf, RefusedConfigurationsAreNamed) {
  fc::EkfConfig c;
  EXPECT_EQ(fc::check(c), fc::EkfConfigError::None);
  c.mag_gate = 0.0F;
  EXPECT_EQ(fc::check(c), fc::EkfConfigError::GateNotPositive);
  c = {};
  c.gps_delay_us = 300'000;
  EXPECT_EQ(fc::check(c), fc::EkfConfigError::DelayTooLong);
  EXPECT_NE(std::string(fc::to_string(fc::check(c))).find("DELAY"), std::string::npos);
  c = {};
  c.baro_noise_m = kNaN;
  EXPECT_EQ(fc::check(c), fc::EkfConfigError::NoiseNotPositive);
  c = {};
  c.airspeed_threshold_m_s = 0.0F;
  EXPECT_EQ(fc::check(c), fc::EkfConfigError::BadThreshold);
  // A refused configuration never produces an estimate.
  SyntheticFlight rest;
  rest.speed_m_s = 0.0F;
  fc::Ekf ekf(c);
  rest.run(ekf, 2.0F);
  EXPECT_EQ(ekf.config_error(), fc::EkfConfigError::BadThreshold);
  EXPECT_FALSE(ekf.output().valid);
}

TEST(Ekf, AlignsOnTheGroundFromAccelerometerAndMagnetometer) {
  SyntheticFlight rest;
  rest.speed_m_s = 0.0F;
  rest.heading0_rad = 1.0F;
  rest.pitch_rad = 5.0F * kDeg;
  rest.roll_rad = -3.0F * kDeg;
  const fc::EkfConfig config = sim_config(rest);
  const float align_s = static_cast<float>(config.align_time_us) * 1e-6F;
  fc::Ekf ekf(config);
  rest.run(ekf, 0.5F * align_s);
  EXPECT_FALSE(ekf.output().valid);  // the average takes EkfConfig::align_time_us
  rest.run(ekf, align_s);
  ASSERT_TRUE(ekf.output().valid);
  EXPECT_TRUE(ekf.status().tilt_align);
  EXPECT_TRUE(ekf.status().yaw_align);
  EXPECT_LT(rest.attitude_error(ekf), 0.05F * kDeg);
  // And it stays put at rest.
  rest.run(ekf, 10.0F);
  EXPECT_LT(rest.attitude_error(ekf), 0.2F * kDeg);
  EXPECT_LT(ekf.output().pos_ned.norm(), 0.05F);
  EXPECT_EQ(ekf.status().filter_reset_count, 0U);
}

TEST(Ekf, FusesEachObservationWhenTheDelayedHorizonReachesIt) {
  SyntheticFlight rest;
  rest.speed_m_s = 0.0F;
  fc::Ekf ekf(sim_config(rest));
  rest.run(ekf, 1.0F);
  ASSERT_TRUE(ekf.output().valid);
  EXPECT_EQ(ekf.horizon_us(), 100'000U);
  // The filter steps every 8 ms: its time is the horizon behind the output, or up to a filter
  // period and a tick more.
  EXPECT_GE(ekf.output().time_us - ekf.time_delayed_us(), 100'000U);
  EXPECT_LT(ekf.output().time_us - ekf.time_delayed_us(),
            100'000U + fc::Ekf::kFilterPeriodUs + rest.tick_us);
  // A GPS sample arriving now is valid 100 ms ago: it waits until the filter gets there.
  ekf.update(rest.imu());  // keep the clock in step with the pushes below
  rest.now_us += rest.tick_us;
  const std::uint64_t arrival = rest.now_us;
  const std::uint32_t fused0 = ekf.status().gps_pos.fused;
  ekf.push_gps({arrival, Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()});
  int ticks = 0;
  while (ekf.status().gps_pos.fused == fused0 && ticks < 100) {
    ekf.update(rest.imu());
    rest.now_us += rest.tick_us;
    ++ticks;
    if (ekf.status().gps_pos.fused == fused0) {
      EXPECT_LT(ekf.time_delayed_us(), arrival - 100'000U + 4 * fc::Ekf::kFilterPeriodUs);
    }
  }
  EXPECT_EQ(ekf.status().gps_pos.fused, fused0 + 1);
  EXPECT_GE(ekf.time_delayed_us(), arrival - 100'000U);
  // Fused in the first filter step at or after its time of validity, on the fusion tick after
  // the velocity of the same sample (GPS goes before the other groups): measured 12 ms.
  std::printf("GPS position fused %.0f ms after its time of validity\n",
              static_cast<double>(ekf.time_delayed_us() - (arrival - 100'000U)) * 1e-3);
  EXPECT_LT(ekf.time_delayed_us(), arrival - 100'000U + 4 * fc::Ekf::kFilterPeriodUs);
}

TEST(Ekf, ConvergesInATurningFlightWithWind) {
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 80.0F);
  ASSERT_TRUE(ekf.output().valid);
  EXPECT_LT(f.attitude_error(ekf), 1.0F * kDeg);
  EXPECT_LT(f.position_error(ekf), 0.5F);
  EXPECT_LT((ekf.output().wind_ne_m_s - f.wind_ne_m_s).norm(), 0.5F);
  EXPECT_TRUE(ekf.status().gps);
  EXPECT_TRUE(ekf.status().wind);
  EXPECT_TRUE(ekf.status().fuse_aspd);
  EXPECT_GT(ekf.status().mag.fused, 1000U);
  EXPECT_EQ(ekf.status().filter_reset_count, 0U);
  EXPECT_LT(ekf.status().pos_test_ratio, 1.0F);
}

TEST(Ekf, SyntheticSideslipIsFusedEvery150msInTheAirOnly) {
  // The synthetic flight is coordinated (body x along the air-relative velocity): a sideslip of
  // zero is the truth, so every sample passes the gate.
  SyntheticFlight rest;
  rest.speed_m_s = 0.0F;
  fc::Ekf ground(sim_config(rest));
  rest.run(ground, 5.0F);
  EXPECT_EQ(ground.status().sideslip.fused, 0U);
  EXPECT_EQ(ground.status().control_mode_flags() & (1U << 15), 0U);

  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 30.0F);
  const fc::EkfStatus& s = ekf.status();
  std::printf("sideslip: %u fused, %u rejected in 30 s, test ratio %.3f\n", s.sideslip.fused,
              s.sideslip.rejected, static_cast<double>(s.beta_test_ratio));
  EXPECT_GT(s.sideslip.fused, 180U);  // 30 s / 150 ms = 200, less the time before airspeed
  EXPECT_LE(s.sideslip.fused, 201U);
  EXPECT_EQ(s.sideslip.rejected, 0U);
  EXPECT_LT(s.beta_test_ratio, 1.0F);
  EXPECT_NE(s.control_mode_flags() & (1U << 15), 0U);  // EKF2's fuse_beta bit
  EXPECT_LT(f.attitude_error(ekf), 1.0F * kDeg);

  // Off (EKF2_FUSE_BETA 0): never fused.
  fc::EkfConfig off = sim_config(f);
  off.fuse_beta = false;
  fc::Ekf no_beta(off);
  SyntheticFlight g = turning_flight();
  g.run(no_beta, 10.0F);
  EXPECT_EQ(no_beta.status().sideslip.fused, 0U);
}

TEST(Ekf, NoTickCarriesMoreThanOneFusionGroup) {
  // The synthetic sensors arrive on the simulator's schedule: baro and airspeed on the same tick
  // every 20 ms, the magnetometer every 50 ms and GPS every 200 ms on those ticks too, so without
  // the scheduler most 20 ms ticks would carry two to four groups. The groups: GPS velocity, GPS
  // position, magnetometer (its counters change with its second half, z and the declination),
  // air data (barometer, airspeed, sideslip).
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  const auto counts = [](const fc::EkfStatus& s) {
    const auto n = [](const fc::SensorCounters& c) { return c.fused + c.rejected; };
    return std::array<std::uint32_t, 4>{n(s.gps_vel), n(s.gps_pos), n(s.mag),
                                        n(s.baro) + n(s.airspeed) + n(s.sideslip)};
  };
  std::array<std::uint32_t, 4> groups_seen{};
  std::uint32_t ticks = 0, busiest = 0, prediction_ticks = 0, fusing_prediction_ticks = 0;
  for (int k = 0; k < 30 * 250; ++k) {
    const auto before = counts(ekf.status());
    const std::uint64_t delayed = ekf.time_delayed_us();
    f.tick(ekf);
    const bool predicted = ekf.time_delayed_us() != delayed;
    prediction_ticks += predicted ? 1U : 0U;
    const auto after = counts(ekf.status());
    std::uint32_t groups = 0;
    for (std::size_t g = 0; g < 4; ++g) {
      if (after[g] != before[g]) {
        ++groups;
        ++groups_seen[g];
      }
    }
    busiest = std::max(busiest, groups);
    if (predicted && groups > 0) ++fusing_prediction_ticks;
    ++ticks;
  }
  std::printf(
      "%u ticks: GPS velocity %u, GPS position %u, mag %u, air data %u fusion ticks; %u samples "
      "deferred\n",
      ticks, groups_seen[0], groups_seen[1], groups_seen[2], groups_seen[3],
      ekf.status().fusion_deferred);
  EXPECT_EQ(busiest, 1U);
  EXPECT_GT(ekf.status().fusion_deferred, 1000U);  // the contention is real
  // And nothing is lost: every sample of the last 30 s is fused (the queues drain).
  EXPECT_GE(groups_seen[2], 30U * 20U - 5U);   // magnetometer, 20 Hz
  EXPECT_GE(groups_seen[3], 30U * 50U - 30U);  // air data, 50 Hz (from alignment)
  EXPECT_GE(groups_seen[0], 30U * 5U - 3U);    // GPS, 5 Hz (the first one resets instead)
  EXPECT_GE(groups_seen[1], 30U * 5U - 3U);
  EXPECT_EQ(fusing_prediction_ticks, 0U);        // a prediction tick never fuses
  EXPECT_GE(prediction_ticks, ticks / 2 - 30U);  // every other tick, from the horizon's filling
  EXPECT_EQ(ekf.status().filter_reset_count, 0U);
}

TEST(Ekf, TheDelayedHorizonRemovesTheGpsLag) {
  // GPS reports the state 100 ms old. Told so, the filter is exact; told 0 ms, it lags by about
  // speed x delay (1.5 m at 15 m/s).
  SyntheticFlight f = turning_flight();
  fc::Ekf delayed(sim_config(f));
  fc::EkfConfig no_delay = sim_config(f);
  no_delay.gps_delay_us = 0;
  fc::Ekf naive(no_delay);
  SyntheticFlight g = f;
  f.run(delayed, 60.0F);
  g.run(naive, 60.0F);
  EXPECT_LT(f.position_error(delayed), 0.3F);
  EXPECT_GT(g.position_error(naive), 1.0F);
}

TEST(Ekf, AGpsPositionFusedAFilterStepLateIsCarriedToTheStatesTime) {
  // The GPS position group runs on the fusion tick after the velocity's, a filter step (8 ms)
  // after its time of validity; fused as measured, it pulled the state back by speed x 8 ms
  // (0.12 m at 15 m/s, along the track). Carried on the filter's velocity, the delayed state
  // meets the truth of its own time. Straight and level, exact sensors; measured from 20 s on.
  SyntheticFlight f;
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 20.0F);
  ASSERT_TRUE(ekf.output().valid);
  float worst = 0.0F;
  for (int k = 0; k < 20 * 250; ++k) {
    f.tick(ekf);
    const float t = static_cast<float>(ekf.time_delayed_us()) * 1e-6F;
    worst = std::max(worst, (ekf.state().pos_ned - f.position(t)).norm());
  }
  std::printf("straight at 15 m/s: delayed state's position error %.3f m worst\n",
              static_cast<double>(worst));
  EXPECT_LT(worst, 0.02F);
  EXPECT_EQ(ekf.status().gps_pos.rejected, 0U);
}

TEST(Ekf, NonFiniteSamplesOfEveryTypeAreCountedAndSkipped) {
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 40.0F);
  for (int k = 0; k < 10; ++k) {
    const std::uint64_t t = f.now_us;
    ekf.push_gps({t, Eigen::Vector3f(kNaN, 0.0F, 0.0F), Eigen::Vector3f::Zero()});
    ekf.push_gps({t, Eigen::Vector3f::Zero(), Eigen::Vector3f(0.0F, kNaN, 0.0F)});
    ekf.push_baro({t, kNaN});
    ekf.push_mag({t, Eigen::Vector3f(0.2F, kNaN, 0.4F)});
    ekf.push_airspeed({t, std::numeric_limits<float>::infinity()});
    fc::ImuSample bad = f.imu();
    bad.gyro_rad_s.y() = kNaN;
    ekf.update(bad);
    f.now_us += f.tick_us;
    bad = f.imu();
    bad.accel_m_s2.z() = kNaN;
    ekf.update(bad);
    f.now_us += f.tick_us;
    f.run(ekf, 1.0F);
    ASSERT_TRUE(ekf.output().q_nb.coeffs().allFinite());
    ASSERT_TRUE(ekf.output().pos_ned.allFinite());
    ASSERT_TRUE(ekf.output().vel_ned.allFinite());
    ASSERT_TRUE(ekf.output().rates_b.allFinite());
  }
  const fc::EkfStatus& s = ekf.status();
  EXPECT_EQ(s.gps_pos.non_finite, 20U);  // a GPS sample carries both; either NaN drops it
  EXPECT_EQ(s.baro.non_finite, 10U);
  EXPECT_EQ(s.mag.non_finite, 10U);
  EXPECT_EQ(s.airspeed.non_finite, 10U);
  EXPECT_EQ(s.imu.non_finite, 20U);
  EXPECT_EQ(s.filter_reset_count, 0U);
  EXPECT_LT(f.attitude_error(ekf), 1.0F * kDeg);
  EXPECT_LT(f.position_error(ekf), 0.5F);
}

TEST(Ekf, ADivergedFilterResetsFromTheSensorsAndSaysSo) {
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 30.0F);
  ASSERT_EQ(ekf.status().filter_reset_count, 0U);
  // A finite but absurd specific force overflows the prediction: the covariance stops being
  // finite and positive once the sample reaches the delayed horizon.
  fc::ImuSample absurd = f.imu();
  absurd.accel_m_s2 = {3e30F, -3e30F, 3e30F};
  ekf.update(absurd);
  f.now_us += f.tick_us;
  f.run(ekf, 0.5F);
  EXPECT_EQ(ekf.status().filter_reset_count, 1U);
  EXPECT_TRUE(ekf.status().reset_from_sensors);
  EXPECT_NE(
      ekf.status().filter_fault_flags & static_cast<std::uint16_t>(fc::FilterFault::Covariance), 0);
  EXPECT_TRUE(ekf.output().valid);
  EXPECT_TRUE(ekf.output().pos_ned.allFinite());
  // It recovers on the sensors.
  f.run(ekf, 40.0F);
  EXPECT_EQ(ekf.status().filter_reset_count, 1U);
  EXPECT_LT(f.attitude_error(ekf), 2.0F * kDeg);
  EXPECT_LT(f.position_error(ekf), 1.0F);
}

TEST(Ekf, PersistentlyRejectedGpsResetsVelocityAndPosition) {
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 30.0F);
  // From now on GPS claims the aircraft is 200 m further north: every sample fails the gate
  // until the reset (EkfConfig::gps_reset_timeout_us) moves the filter onto it.
  const Eigen::Vector3f jump(200.0F, 0.0F, 0.0F);
  const std::uint32_t rejected0 = ekf.status().gps_pos.rejected;
  for (int k = 0; k < 16 * 250; ++k) {  // position alone: reset after 2 x 7 s
    if (f.due(200'000)) {
      const float tv = static_cast<float>(f.now_us - f.gps_delay_us) * 1e-6F;
      ekf.push_gps({f.now_us, f.position(tv) + jump, f.velocity(tv)});
    }
    const float t = f.time_s();
    if (f.due(20'000)) {
      ekf.push_baro({f.now_us, f.baro_datum_m - f.position(t).z()});
      ekf.push_airspeed({f.now_us, f.tas(t)});
    }
    if (f.due(50'000)) ekf.push_mag({f.now_us, f.attitude(t).conjugate() * f.earth_field_gauss});
    ekf.update(f.imu());
    f.now_us += f.tick_us;
  }
  EXPECT_GT(ekf.status().gps_pos.rejected, rejected0 + 60U);  // 14 s at 5 Hz
  EXPECT_EQ(ekf.status().pos_reset_count, 1U);
  const float t = static_cast<float>(f.now_us - f.tick_us) * 1e-6F;
  EXPECT_LT((ekf.output().pos_ned - (f.position(t) + jump)).norm(), 1.0F);
}

TEST(Ekf, DeadReckonsThroughA30sGpsLossOnAirspeedAndWind) {
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 60.0F);  // wind learnt in the turn
  ASSERT_LT(f.position_error(ekf), 0.5F);
  // 30 s without GPS: every other sensor as before.
  float worst = 0.0F;
  for (int k = 0; k < 30 * 250; ++k) {
    const float t = f.time_s();
    if (f.due(20'000)) {
      ekf.push_baro({f.now_us, f.baro_datum_m - f.position(t).z()});
      ekf.push_airspeed({f.now_us, f.tas(t)});
    }
    if (f.due(50'000)) ekf.push_mag({f.now_us, f.attitude(t).conjugate() * f.earth_field_gauss});
    ekf.update(f.imu());
    f.now_us += f.tick_us;
    worst = std::max(worst, f.position_error(ekf));
  }
  std::printf("30 s without GPS: position error %.2f m at the end, %.2f m worst\n",
              static_cast<double>(f.position_error(ekf)), static_cast<double>(worst));
  EXPECT_FALSE(ekf.status().gps);  // aiding ends after 10 s without GPS
  EXPECT_TRUE(ekf.status().fuse_aspd);
  EXPECT_LT(worst, 10.0F);
  EXPECT_TRUE(ekf.output().pos_ned.allFinite());
  // GPS returns: aiding restarts with a reset, and the error is back to GPS accuracy.
  f.run(ekf, 5.0F);
  EXPECT_TRUE(ekf.status().gps);
  EXPECT_LT(f.position_error(ekf), 0.5F);
}

TEST(Ekf, AMagnetometerOffsetIsLearntSlowlyAndCostsHeading) {
  // From 30 s the magnetometer reads 0.08 G more on body x (a magnetised payload switched on):
  // inside the gate, so it is fused; the body-field states take it up only slowly (EKF2_MAG_B_NOISE
  // 1e-4 G/s) and meanwhile the heading absorbs part of it. Measured: 7.4 deg worst (6.5 before
  // the 8 ms filter step), 0.055 of the 0.08 G learnt. The bounds are what this version reaches,
  // not a goal.
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 30.0F);
  const Eigen::Vector3f offset(0.08F, 0.0F, 0.0F);
  float worst = 0.0F;
  for (int k = 0; k < 60 * 250; ++k) {
    const float t = f.time_s();
    if (f.due(20'000)) {
      ekf.push_baro({f.now_us, f.baro_datum_m - f.position(t).z()});
      ekf.push_airspeed({f.now_us, f.tas(t)});
    }
    if (f.due(50'000)) {
      ekf.push_mag({f.now_us, f.attitude(t).conjugate() * f.earth_field_gauss + offset});
    }
    if (f.due(200'000)) {
      const float tv = static_cast<float>(f.now_us - f.gps_delay_us) * 1e-6F;
      ekf.push_gps({f.now_us, f.position(tv), f.velocity(tv)});
    }
    ekf.update(f.imu());
    f.now_us += f.tick_us;
    worst = std::max(worst, f.attitude_error(ekf));
  }
  std::printf("magnetometer offset 0.08 G: attitude error %.2f deg worst, body field x %.3f G\n",
              static_cast<double>(worst / kDeg),
              static_cast<double>(ekf.state().mag_body_gauss.x()));
  EXPECT_LT(worst, 8.0F * kDeg);
  EXPECT_LT(f.attitude_error(ekf), 5.0F * kDeg);
  EXPECT_GT(ekf.state().mag_body_gauss.x(), 0.04F);
  EXPECT_EQ(ekf.status().filter_reset_count, 0U);
}

TEST(Ekf, AStuckAirspeedSensorDoesNotPullTheNavigationStates) {
  // From 30 s the pitot reads a constant 14 m/s. With GPS aiding only the wind learns from
  // airspeed, so attitude and position stay as good as before (the wind states soak the error up,
  // so the samples even pass the gate: measured 0 refused).
  SyntheticFlight f = turning_flight();
  fc::Ekf ekf(sim_config(f));
  f.run(ekf, 30.0F);
  float worst_att = 0.0F, worst_pos = 0.0F;
  for (int k = 0; k < 60 * 250; ++k) {
    const float t = f.time_s();
    if (f.due(20'000)) {
      ekf.push_baro({f.now_us, f.baro_datum_m - f.position(t).z()});
      ekf.push_airspeed({f.now_us, 14.0F});
    }
    if (f.due(50'000)) ekf.push_mag({f.now_us, f.attitude(t).conjugate() * f.earth_field_gauss});
    if (f.due(200'000)) {
      const float tv = static_cast<float>(f.now_us - f.gps_delay_us) * 1e-6F;
      ekf.push_gps({f.now_us, f.position(tv), f.velocity(tv)});
    }
    ekf.update(f.imu());
    f.now_us += f.tick_us;
    worst_att = std::max(worst_att, f.attitude_error(ekf));
    worst_pos = std::max(worst_pos, f.position_error(ekf));
  }
  std::printf(
      "airspeed stuck at 14 m/s: attitude %.2f deg worst, position %.2f m worst, %u of "
      "%u airspeed samples refused\n",
      static_cast<double>(worst_att / kDeg), static_cast<double>(worst_pos),
      ekf.status().airspeed.rejected, ekf.status().airspeed.rejected + ekf.status().airspeed.fused);
  EXPECT_LT(worst_att, 1.0F * kDeg);
  EXPECT_LT(worst_pos, 0.5F);
  EXPECT_EQ(ekf.status().filter_reset_count, 0U);
}

}  // namespace
