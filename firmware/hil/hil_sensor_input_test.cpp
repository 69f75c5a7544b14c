// SPDX-License-Identifier: MIT
#include "firmware/hil/hil_sensor_input.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "firmware/hil/fw_land_detector.hpp"
#include "shared/mavlink/mav_enums.hpp"

namespace {

namespace mav = fc::mavlink;

/// At rest, level, at sea level on the ISA day: what a simulator sends on the ground.
mav::HilSensor at_rest() {
  mav::HilSensor m;
  m.time_usec = 8000;
  m.zacc = -9.80665F;
  m.xmag = 0.21F;
  m.ymag = 0.01F;
  m.zmag = 0.43F;
  m.abs_pressure = 1013.25F;
  m.diff_pressure = 0.0F;
  m.temperature = 15.0F;
  m.fields_updated = mav::kHilSensorAllFields;
  return m;
}

mav::HilGps good_fix() {
  mav::HilGps g;
  g.lat = 473977418;
  g.lon = 85455939;
  g.alt = 488000;
  g.eph = 71;
  g.epv = 75;
  g.vn = 1500;
  g.ve = -250;
  g.vd = 30;
  g.fix_type = 3;
  g.satellites_visible = 10;
  return g;
}

fw::LocalProjection home() {
  fw::LocalProjection p;
  p.set_origin({473977418, 85455939, 488000});
  return p;
}

TEST(HilSensorInput, UnitsAreConvertedAsPx4Does) {
  mav::HilSensor m = at_rest();
  m.xgyro = 0.1F;
  m.ygyro = -0.2F;
  m.zgyro = 0.3F;
  // 100 m up on the ISA day: 1001.29 hPa, 14.35 degC. 1.5 hPa of pitot pressure is
  // 15.65 m/s indicated, a little more true (thinner air).
  m.abs_pressure = 1001.29F;
  m.temperature = 14.35F;
  m.diff_pressure = 1.5F;
  const mav::HilGps g = good_fix();
  const fw::SensorInput in = fw::hil_sensor_input(m, 0.004F, &g, home(), true);
  EXPECT_EQ(in.imu.time_us, 8000U);
  EXPECT_FLOAT_EQ(in.imu.dt_s, 0.004F);
  EXPECT_EQ(in.imu.gyro_rad_s, Eigen::Vector3f(0.1F, -0.2F, 0.3F));
  EXPECT_EQ(in.imu.accel_m_s2, Eigen::Vector3f(0.0F, 0.0F, -9.80665F));
  EXPECT_TRUE(in.mag_fresh);
  EXPECT_EQ(in.mag.field_gauss, Eigen::Vector3f(0.21F, 0.01F, 0.43F));
  EXPECT_TRUE(in.baro_fresh);
  EXPECT_NEAR(in.baro.alt_m, 100.0F, 0.1F);
  EXPECT_TRUE(in.airspeed_fresh);
  EXPECT_TRUE(in.airspeed_valid);
  EXPECT_NEAR(in.airspeed_ias_m_s, std::sqrt(2.0F * 150.0F / 1.225F), 1e-3F);
  const float rho = 100129.0F / (287.053F * (14.35F + 273.15F));
  EXPECT_NEAR(in.airspeed.tas_m_s, std::sqrt(2.0F * 150.0F / rho), 1e-3F);
  EXPECT_GT(in.airspeed.tas_m_s, in.airspeed_ias_m_s);
  EXPECT_TRUE(in.gps_fresh);
  EXPECT_EQ(in.gps.time_us, 8000U);
  EXPECT_EQ(in.gps.pos_ned_m, Eigen::Vector3f::Zero());  // the fix is home
  EXPECT_NEAR(in.gps.vel_ned_m_s.x(), 15.0F, 1e-5F);
  EXPECT_NEAR(in.gps.vel_ned_m_s.y(), -2.5F, 1e-5F);
  EXPECT_NEAR(in.gps.vel_ned_m_s.z(), 0.3F, 1e-5F);
  EXPECT_TRUE(in.landed);
}

TEST(HilSensorInput, GpsPositionIsAboutTheOrigin) {
  mav::HilGps g = good_fix();
  g.lat += 900;     // ~10 m north
  g.alt += 12'000;  // 12 m up
  const fw::SensorInput in = fw::hil_sensor_input(at_rest(), 0.004F, &g, home(), false);
  EXPECT_NEAR(in.gps.pos_ned_m.x(), 900.0 * 6'371'000.0 * 1e-7 * M_PI / 180.0, 1e-3);
  EXPECT_NEAR(in.gps.pos_ned_m.y(), 0.0F, 1e-6F);
  EXPECT_NEAR(in.gps.pos_ned_m.z(), -12.0F, 1e-6F);
  // No new fix (or no origin yet): not fresh.
  EXPECT_FALSE(fw::hil_sensor_input(at_rest(), 0.004F, nullptr, home(), false).gps_fresh);
  EXPECT_FALSE(fw::hil_sensor_input(at_rest(), 0.004F, &g, fw::LocalProjection{}, false).gps_fresh);
}

TEST(HilSensorInput, OnlyTheUpdatedSensorsAreFresh) {
  mav::HilSensor m = at_rest();
  m.fields_updated = fw::hil_field::kAccel | fw::hil_field::kGyro;
  fw::SensorInput in = fw::hil_sensor_input(m, 0.004F, nullptr, home(), true);
  EXPECT_FALSE(in.mag_fresh);
  EXPECT_FALSE(in.baro_fresh);
  EXPECT_FALSE(in.airspeed_fresh);
  // The held airspeed is still the controllers' (a pitot's latest sample).
  EXPECT_TRUE(in.airspeed_valid);
  m.fields_updated |= fw::hil_field::kMag;
  in = fw::hil_sensor_input(m, 0.004F, nullptr, home(), true);
  EXPECT_TRUE(in.mag_fresh);
  EXPECT_FALSE(in.baro_fresh);
  m.fields_updated = fw::hil_field::kAccel | fw::hil_field::kGyro | 0x0C0;  // two of three axes
  EXPECT_FALSE(fw::hil_sensor_input(m, 0.004F, nullptr, home(), true).mag_fresh);
  m.fields_updated = fw::hil_field::kAccel | fw::hil_field::kGyro | fw::hil_field::kAbsPressure |
                     fw::hil_field::kDiffPressure;
  in = fw::hil_sensor_input(m, 0.004F, nullptr, home(), true);
  EXPECT_TRUE(in.baro_fresh);
  EXPECT_TRUE(in.airspeed_fresh);
}

TEST(HilSensorInput, NegativePitotPressureIsNoAirspeedAndZeroStaticPressureIsInvalid) {
  mav::HilSensor m = at_rest();
  m.diff_pressure = -0.02F;  // noise at rest
  fw::SensorInput in = fw::hil_sensor_input(m, 0.004F, nullptr, home(), true);
  EXPECT_EQ(in.airspeed_ias_m_s, 0.0F);
  EXPECT_EQ(in.airspeed.tas_m_s, 0.0F);
  EXPECT_TRUE(in.airspeed_valid);
  // No static pressure yet (the baro has not sampled, not flagged): no true airspeed to fuse.
  m.abs_pressure = 0.0F;
  m.diff_pressure = 1.0F;
  m.fields_updated = fw::hil_field::kAccel | fw::hil_field::kGyro | fw::hil_field::kDiffPressure;
  ASSERT_EQ(fw::check_hil_sensor(m), fw::HilReject::None);
  in = fw::hil_sensor_input(m, 0.004F, nullptr, home(), true);
  EXPECT_FALSE(in.airspeed_valid);
  EXPECT_FALSE(in.airspeed_fresh);
}

TEST(HilSensorInput, BrokenMessagesAreRefusedWhole) {
  EXPECT_EQ(fw::check_hil_sensor(at_rest()), fw::HilReject::None);
  mav::HilSensor m = at_rest();
  m.pressure_alt = NAN;  // any field, used or not
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::NonFinite);
  m = at_rest();
  m.ygyro = INFINITY;
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::NonFinite);
  m = at_rest();
  m.fields_updated &= ~0x010U;  // one gyro axis not new: no IMU sample
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::NoImu);
  m = at_rest();
  m.xacc = 200.0F;  // beyond +-16 g
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::OutOfRange);
  m = at_rest();
  m.zgyro = 40.0F;  // beyond 2000 deg/s
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::OutOfRange);
  m = at_rest();
  m.zmag = 20.0F;
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::OutOfRange);
  m.fields_updated &= ~fw::hil_field::kMag;  // not new: its range is not checked
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::None);
  m = at_rest();
  m.abs_pressure = 5.0F;
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::OutOfRange);
  m = at_rest();
  m.diff_pressure = 80.0F;
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::OutOfRange);
  m = at_rest();
  m.temperature = 100.0F;
  EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::OutOfRange);
}

TEST(HilSensorInput, GpsRangeAndEkf2QualityRequirements) {
  mav::HilGps g = good_fix();
  EXPECT_EQ(fw::check_hil_gps(g), fw::HilReject::None);
  EXPECT_TRUE(fw::hil_gps_usable(g));
  g.lon = 1'800'000'001;
  EXPECT_EQ(fw::check_hil_gps(g), fw::HilReject::OutOfRange);
  g = good_fix();
  g.fix_type = 9;
  EXPECT_EQ(fw::check_hil_gps(g), fw::HilReject::OutOfRange);
  g = good_fix();
  g.fix_type = 2;  // 2-D fix
  EXPECT_FALSE(fw::hil_gps_usable(g));
  g = good_fix();
  g.satellites_visible = 5;
  EXPECT_FALSE(fw::hil_gps_usable(g));
  g.satellites_visible = 0xFF;  // unknown
  EXPECT_FALSE(fw::hil_gps_usable(g));
  g = good_fix();
  g.eph = 301;
  EXPECT_FALSE(fw::hil_gps_usable(g));
  g.eph = 300;
  EXPECT_TRUE(fw::hil_gps_usable(g));
  g.epv = 0xFFFF;  // unknown
  EXPECT_FALSE(fw::hil_gps_usable(g));
}

fw::SensorInput flying_input(std::uint64_t t_us, float tas) {
  fw::SensorInput in;
  in.imu.time_us = t_us;
  in.imu.accel_m_s2 = {0.0F, 0.0F, -9.8F};
  in.airspeed_valid = true;
  in.airspeed.tas_m_s = tas;
  return in;
}

TEST(FwLandDetector, AirborneAtOnceLandedAfterTwoStillSeconds) {
  fw::FwLandDetector d;
  EXPECT_TRUE(d.update(flying_input(0, 0.0F)));      // starts landed
  EXPECT_FALSE(d.update(flying_input(4000, 9.0F)));  // above LNDFW_AIRSPD_MAX
  std::uint64_t t = 8000;
  EXPECT_FALSE(d.update(flying_input(t, 2.0F)));
  for (; t < 8000 + 1'996'000; t += 4000) EXPECT_FALSE(d.update(flying_input(t, 2.0F))) << t;
  EXPECT_TRUE(d.update(flying_input(8000 + 2'000'000, 2.0F)));
  // A GPS velocity above LNDFW_VEL_XY_MAX, or a catapult's push, is flying.
  fw::SensorInput g = flying_input(t + 4000, 0.0F);
  g.gps_fresh = true;
  g.gps.vel_ned_m_s = {6.0F, 0.0F, 0.0F};
  EXPECT_FALSE(d.update(g));
  fw::FwLandDetector d2;
  fw::SensorInput push = flying_input(0, 0.0F);
  push.imu.accel_m_s2 = {40.0F, 0.0F, -9.8F};
  EXPECT_TRUE(d2.update(flying_input(0, 0.0F)));
  EXPECT_FALSE(d2.update(push));  // filtered: 0.2 * 40 = 8 m/s^2 is not below the limit
}

}  // namespace
