// SPDX-License-Identifier: MIT
// The height source (EKF2 v1.10's controlHeightSensorTimeouts, README.md "Height source"): GPS
// height fusion against a dense Kalman update written out here, the switch from a barometer that
// has failed its gate for the height timeout (or stopped) to GPS, the way back when GPS stops, the
// accelerometer-blame rule, and clean flights that never switch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>

#include "shared/estimation/ekf.hpp"
#include "shared/estimation/testing/synthetic_flight.hpp"

namespace {

using fc::testing::sim_config;
using fc::testing::SyntheticFlight;
using fc::testing::turning_flight;
namespace ekf = fc::ekf;

constexpr std::uint32_t kGpsHgtBit = 1U << 11;
constexpr std::uint32_t kBaroHgtBit = 1U << 9;

/// What a test does to one tick's samples (time of the tick in s): edits them in place.
using Edit = std::function<void(float, SyntheticFlight::TickSamples&)>;

void run(SyntheticFlight& f, fc::Ekf& e, float seconds, const Edit& edit,
         const std::function<void()>& after_tick = {}) {
  const auto ticks = static_cast<int>(seconds * 1e6F / static_cast<float>(f.tick_us));
  for (int k = 0; k < ticks; ++k) {
    SyntheticFlight::TickSamples s = f.samples();
    edit(f.time_s(), s);
    s.apply(e);
    f.now_us += f.tick_us;
    if (after_tick) after_tick();
  }
}

float height_error(const SyntheticFlight& f, const fc::Ekf& e) {
  const float t = static_cast<float>(f.now_us - f.tick_us) * 1e-6F;
  return std::fabs(e.output().pos_ned.z() - f.position(t).z());
}

/// The barometer reads `step` m higher from `t0` s. (A drift the filter follows instead: its
/// vertical velocity goes with the barometer and GPS velocity is refused, even at 3 m/s, so the
/// barometer is never refused; README.md.)
Edit baro_step(float t0, float step) {
  return [t0, step](float t, SyntheticFlight::TickSamples& s) {
    if (t >= t0) s.baro.alt_m += step;
  };
}

TEST(EkfHeightSource, GpsHeightIsADenseScalarUpdateOfTheDownPosition) {
  // After the switch every GPS position group fuses north, east and then the height, one scalar
  // at a time. Written out densely for this case: the height's Jacobian is -1 at the down
  // position (height = -p_d), its innovation z - (-p_d) after the corrections north and east made,
  // R = (1.5 EKF2_GPS_P_NOISE)^2, K = P h / (h P h^T + R), P <- P - K h^T P.
  SyntheticFlight f = turning_flight();
  fc::Ekf e(sim_config(f));
  const Edit drift = baro_step(30.0F, 30.0F);
  // From 45 s (GPS height is the source by then) GPS height has a 0.4 m sinusoid, so the
  // innovations are not zero. Every pushed sample is kept: each velocity group takes the oldest
  // queued one (alignment drops what came before it), the next position group the same one.
  std::deque<fc::GpsSample> pushed;
  fc::GpsSample taken;
  bool have_taken = false;
  int checked = 0;
  float worst_state = 0.0F, worst_cov = 0.0F, worst_innov = 0.0F;
  for (int k = 0; k < 55 * 250; ++k) {
    SyntheticFlight::TickSamples s = f.samples();
    drift(f.time_s(), s);
    if (s.has_gps) {
      if (f.time_s() >= 45.0F) s.gps.pos_ned_m.z() += 0.4F * std::sin(0.7F * f.time_s());
      pushed.push_back(s.gps);
    }
    const bool was_valid = e.output().valid;
    const ekf::State x0 = e.state();
    const ekf::Covariance p0 = e.covariance();
    const std::uint32_t fused0 = e.status().gps_height.fused;
    s.apply(e);
    f.now_us += f.tick_us;
    if (!was_valid) {
      pushed.clear();
      continue;
    }
    const fc::FusionGroup group = e.status().last_tick_fusion;
    if (group == fc::FusionGroup::GpsVel) {
      ASSERT_FALSE(pushed.empty());
      taken = pushed.front();
      have_taken = true;
      pushed.pop_front();
    }
    if (group != fc::FusionGroup::GpsPos || e.status().gps_height.fused != fused0 + 1) continue;
    ASSERT_TRUE(have_taken);
    const fc::GpsSample& g = taken;
    ekf::Covariance p = p0;
    ekf::ErrorVector dx = ekf::ErrorVector::Zero();
    const auto update = [&](int index, float sign, float z, float predicted, float r) {
      ekf::ErrorVector h = ekf::ErrorVector::Zero();
      h(index) = sign;
      const float innov = z - predicted - h.dot(dx);
      const float s_var = h.dot(p * h) + r;
      const ekf::ErrorVector gain = p * h / s_var;
      dx += gain * innov;
      p -= gain * (h.transpose() * p);
    };
    // The sample is valid at its arrival less the GPS delay and is carried to the state's time on
    // the filter's velocity (the position group runs a filter step after the velocity's).
    const float since_valid_s =
        static_cast<float>(e.time_delayed_us() - (g.time_us - f.gps_delay_us)) * 1e-6F;
    const Eigen::Vector3f z = g.pos_ned_m + x0.vel_ned * since_valid_s;
    const float var_ne = 0.5F * 0.5F, var_h = 0.75F * 0.75F;
    update(ekf::kPos, 1.0F, z.x(), x0.pos_ned.x(), var_ne);
    update(ekf::kPos + 1, 1.0F, z.y(), x0.pos_ned.y(), var_ne);
    update(ekf::kPos + 2, -1.0F, -z.z(), -x0.pos_ned.z(), var_h);
    worst_innov = std::max(worst_innov, std::fabs(z.z() - x0.pos_ned.z()));
    ekf::State x = x0;
    ekf::inject(x, dx);
    worst_state = std::max({worst_state, (x.pos_ned - e.state().pos_ned).norm(),
                            (x.vel_ned - e.state().vel_ned).norm(),
                            (x.accel_bias_m_s2 - e.state().accel_bias_m_s2).norm()});
    worst_cov = std::max(worst_cov, (p - e.covariance()).cwiseAbs().maxCoeff());
    ++checked;
  }
  std::printf(
      "GPS height fusion: %d groups checked, largest height innovation %.2f m; state %.2e, "
      "covariance %.2e worst\n",
      checked, static_cast<double>(worst_innov), static_cast<double>(worst_state),
      static_cast<double>(worst_cov));
  ASSERT_TRUE(e.status().gps_hgt) << "the jumped barometer handed over to GPS";
  EXPECT_GE(checked, 40);  // from the switch (near 40 s) at 5 Hz
  EXPECT_GT(worst_innov, 0.2F);
  EXPECT_LT(worst_state, 1e-4F);
  EXPECT_LT(worst_cov, 1e-5F);
  EXPECT_EQ(e.status().gps_height.rejected, 0U);
}

TEST(EkfHeightSource, ABaroRefusedForTheTimeoutHandsTheHeightToGps) {
  // From 30 s the barometer reads 30 m high, past its gate (5 x sqrt(2^2 + P) m, some 10 m):
  // refused from its first sample on, and 5 s later (EkfConfig::hgt_reset_timeout_us) the height
  // is reset to GPS, which stays its source.
  SyntheticFlight f = turning_flight();
  fc::Ekf e(sim_config(f));
  f.run(e, 30.0F);
  ASSERT_TRUE(e.status().baro_hgt);
  ASSERT_NE(e.status().control_mode_flags() & kBaroHgtBit, 0U);
  std::uint64_t first_rejected_us = 0;
  float worst_after = 0.0F;
  run(f, e, 40.0F, baro_step(30.0F, 30.0F), [&] {
    if (first_rejected_us == 0 && e.status().baro.rejected > 0)
      first_rejected_us = e.time_delayed_us();
    if (e.status().gps_hgt && e.time_delayed_us() > e.status().hgt_source_switch_us + 2'000'000)
      worst_after = std::max(worst_after, height_error(f, e));
  });
  const fc::EkfStatus& s = e.status();
  std::printf(
      "baro 30 m high from 30 s: first refused at %.3f s, switched to GPS at %.3f s; height "
      "error %.3f m worst from 2 s after the switch\n",
      static_cast<double>(first_rejected_us) * 1e-6,
      static_cast<double>(s.hgt_source_switch_us) * 1e-6, static_cast<double>(worst_after));
  ASSERT_NE(first_rejected_us, 0U);
  EXPECT_TRUE(s.gps_hgt);
  EXPECT_FALSE(s.baro_hgt);
  EXPECT_NE(s.control_mode_flags() & kGpsHgtBit, 0U);
  EXPECT_EQ(s.control_mode_flags() & kBaroHgtBit, 0U);
  EXPECT_EQ(s.hgt_source_switch_count, 1U);
  EXPECT_EQ(s.hgt_reset_count, 1U);
  // The timeout runs from the last fused sample: one baro period (20 ms) before the first refused
  // one, which this loop sees up to a fusion tick (8 ms) and a tick (4 ms) late; the check runs
  // every 8 ms filter step.
  EXPECT_GE(s.hgt_source_switch_us, first_rejected_us + 5'000'000 - 32'000);
  EXPECT_LE(s.hgt_source_switch_us, first_rejected_us + 5'000'000 + 8'000);
  EXPECT_GT(s.gps_height.fused, 5U * 30U);
  EXPECT_EQ(s.gps_height.rejected, 0U);
  EXPECT_LT(worst_after, 0.2F);
  EXPECT_LT(s.hgt_test_ratio, 1.0F);
}

TEST(EkfHeightSource, ABaroThatStopsHandsTheHeightToGpsAndAGpsThatStopsHandsItBack) {
  SyntheticFlight f = turning_flight();
  fc::Ekf e(sim_config(f));
  f.run(e, 30.0F);
  // No barometer from 30 s: no height fusion for 5 s, the barometer not fresh: GPS.
  const auto no_baro = [](float, SyntheticFlight::TickSamples& s) { s.has_baro_airspeed = false; };
  run(f, e, 6.0F, no_baro);
  EXPECT_TRUE(e.status().gps_hgt);
  EXPECT_EQ(e.status().hgt_source_switch_count, 1U);
  EXPECT_GE(e.status().hgt_source_switch_us, 35'000'000U - 100'000U);
  EXPECT_LE(e.status().hgt_source_switch_us, 35'100'000U);
  // The barometer returns and GPS stops (airspeed comes back with the barometer): GPS height is
  // not fused for 5 s and GPS is no longer fresh, so the barometer is the source again, reset to.
  const auto no_gps = [](float, SyntheticFlight::TickSamples& s) { s.has_gps = false; };
  const std::uint64_t gps_stop_us = f.now_us;
  run(f, e, 7.0F, no_gps);
  EXPECT_TRUE(e.status().baro_hgt);
  EXPECT_FALSE(e.status().gps_hgt);
  EXPECT_EQ(e.status().hgt_source_switch_count, 2U);
  EXPECT_GE(e.status().hgt_source_switch_us, gps_stop_us + 5'000'000U - 400'000U);
  EXPECT_EQ(e.status().hgt_reset_count, 2U);
  // The baro offset followed the estimate while GPS held the height, so the return is seamless.
  EXPECT_LT(height_error(f, e), 0.5F);
}

TEST(EkfHeightSource, AnAccelerometerToBlameKeepsTheBarometer) {
  // Accelerometer clipping: the specific force reads 4 m/s^2 short of gravity from 30 s, so the
  // inertial solution falls away from baro and GPS velocity alike (a height and a vertical
  // velocity innovation, both positive, whose normalised product exceeds 3^2): the filter resets
  // its height to the barometer (0.5 s of it), and the source stays the barometer.
  SyntheticFlight f = turning_flight();
  fc::Ekf e(sim_config(f));
  f.run(e, 30.0F);
  run(f, e, 10.0F, [](float, SyntheticFlight::TickSamples& s) { s.imu.accel_m_s2.z() += 4.0F; });
  std::printf("accelerometer 4 m/s^2 short: %u height resets, %u source switches\n",
              e.status().hgt_reset_count, e.status().hgt_source_switch_count);
  EXPECT_TRUE(e.status().baro_hgt);
  EXPECT_EQ(e.status().hgt_source_switch_count, 0U);
  EXPECT_GE(e.status().hgt_reset_count, 1U);
}

TEST(EkfHeightSource, CleanFlightsNeverSwitch) {
  // 300 s of exact sensors, straight and turning, with and without wind.
  for (const float rate : {0.0F, 0.15F, -0.3F}) {
    SyntheticFlight f = turning_flight();
    f.yaw_rate_rad_s = rate;
    fc::Ekf e(sim_config(f));
    float worst_ratio = 0.0F;
    run(
        f, e, 300.0F, [](float, SyntheticFlight::TickSamples&) {},
        [&] { worst_ratio = std::max(worst_ratio, e.status().hgt_test_ratio); });
    EXPECT_TRUE(e.status().baro_hgt) << rate;
    EXPECT_EQ(e.status().hgt_source_switch_count, 0U) << rate;
    EXPECT_EQ(e.status().hgt_reset_count, 0U) << rate;
    EXPECT_EQ(e.status().baro.rejected, 0U) << rate;
    EXPECT_LT(worst_ratio, 0.5F) << rate;
  }
}

}  // namespace
