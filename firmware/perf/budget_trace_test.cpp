// SPDX-License-Identifier: MIT
#include "firmware/perf/budget_trace.hpp"

#include <gtest/gtest.h>

namespace {

using namespace fw::trace;

TEST(BudgetTrace, HeaderLayoutIsLittleEndianAtFixedOffsets) {
  Header h;
  h.param_count = 0x0102;
  h.mission_count = 7;
  h.record_count = 0x01020304;
  h.seed = 0x1122334455667788ULL;
  std::array<std::uint8_t, kHeaderBytes> b{};
  encode_header(h, b);
  EXPECT_EQ(b[0], 'F');
  EXPECT_EQ(b[3], 'T');
  EXPECT_EQ(b[4], 4);  // version 4 (records carry the sensor samples, both IMUs')
  EXPECT_EQ(b[5], 0);
  EXPECT_EQ(b[6], 0x02);  // param_count low byte first
  EXPECT_EQ(b[7], 0x01);
  EXPECT_EQ(b[8], 7);
  EXPECT_EQ(b[12], 0x04);  // record_count
  EXPECT_EQ(b[15], 0x01);
  EXPECT_EQ(b[16], 0x88);  // seed
  EXPECT_EQ(b[23], 0x11);
  Header back;
  ASSERT_EQ(decode_header(b, back), DecodeError::TooManyParams);  // 258 > 64 is refused
  h.param_count = 3;
  encode_header(h, b);
  ASSERT_EQ(decode_header(b, back), DecodeError::None);
  EXPECT_EQ(back.param_count, 3);
  EXPECT_EQ(back.mission_count, 7);
  EXPECT_EQ(back.record_count, 0x01020304U);
  EXPECT_EQ(back.seed, 0x1122334455667788ULL);
}

TEST(BudgetTrace, BadMagicAndVersionAreNamed) {
  std::array<std::uint8_t, kHeaderBytes> b{};
  encode_header(Header{}, b);
  Header h;
  b[4] = static_cast<std::uint8_t>(kVersion + 1);
  EXPECT_EQ(decode_header(b, h), DecodeError::BadVersion);
  b[0] = 'X';
  EXPECT_EQ(decode_header(b, h), DecodeError::BadMagic);
  EXPECT_NE(to_string(DecodeError::BadMagic).find("FWBT"), std::string_view::npos);
}

TEST(BudgetTrace, RecordRoundTripsExactlyAndHasTheDocumentedLayout) {
  Record r;
  r.now_us = 4000;
  fw::SensorInput& s = r.sensors;
  s.imu.time_us = 3990;
  s.imu.dt_s = 1.0F;
  s.imu.gyro_rad_s = {0.1F, -0.2F, 0.3F};
  s.imu.accel_m_s2 = {0.2F, 0.0F, -9.81F};
  s.gps = {3800, {10.0F, 20.0F, -30.0F}, {15.0F, 0.5F, -1.0F}};
  s.gps_fresh = true;
  s.baro = {3700, 123.5F};
  s.mag = {3600, {0.21F, 0.01F, 0.43F}};
  s.mag_fresh = true;
  s.airspeed = {3500, 14.75F};
  s.airspeed_ias_m_s = 14.5F;
  s.airspeed_valid = true;
  s.landed = true;
  r.rc.time_us = 3000;
  r.rc.channel_count = 12;  // only 8 are recorded
  r.rc.pulse_us[7] = 2000;
  std::array<std::uint8_t, kRecordBytes> b{};
  encode_record(r, b);
  EXPECT_EQ(b[0], 0xA0);  // 4000 = 0x0FA0
  EXPECT_EQ(b[1], 0x0F);
  // imu.dt = 1.0f = 0x3F800000 right after now_us and the IMU's time.
  EXPECT_EQ(b[16], 0x00);
  EXPECT_EQ(b[18], 0x80);
  EXPECT_EQ(b[19], 0x3F);
  EXPECT_EQ(b[8 + kSensorBytes - 1], 1 | 4 | 16 | 32);  // flags: GPS, mag, airspeed valid, landed
  EXPECT_EQ(b[8 + kSensorBytes + 8], 8);                // channel count clamped to kRcChannels
  const Record d = decode_record(b);
  EXPECT_EQ(d.now_us, 4000U);
  const fw::SensorInput& e = d.sensors;
  EXPECT_EQ(e.imu.time_us, 3990U);
  EXPECT_EQ(e.imu.dt_s, 1.0F);
  EXPECT_EQ(e.imu.gyro_rad_s, s.imu.gyro_rad_s);
  EXPECT_EQ(e.imu.accel_m_s2, s.imu.accel_m_s2);
  EXPECT_EQ(e.gps.time_us, 3800U);
  EXPECT_EQ(e.gps.pos_ned_m, s.gps.pos_ned_m);
  EXPECT_EQ(e.gps.vel_ned_m_s, s.gps.vel_ned_m_s);
  EXPECT_EQ(e.baro.time_us, 3700U);
  EXPECT_EQ(e.baro.alt_m, 123.5F);
  EXPECT_EQ(e.mag.time_us, 3600U);
  EXPECT_EQ(e.mag.field_gauss, s.mag.field_gauss);
  EXPECT_EQ(e.airspeed.time_us, 3500U);
  EXPECT_EQ(e.airspeed.tas_m_s, 14.75F);
  EXPECT_EQ(e.airspeed_ias_m_s, 14.5F);
  EXPECT_TRUE(e.gps_fresh);
  EXPECT_FALSE(e.baro_fresh);
  EXPECT_TRUE(e.mag_fresh);
  EXPECT_FALSE(e.airspeed_fresh);
  EXPECT_TRUE(e.airspeed_valid);
  EXPECT_TRUE(e.landed);
  EXPECT_EQ(d.rc.time_us, 3000U);
  EXPECT_EQ(d.rc.channel_count, 8);
  EXPECT_EQ(d.rc.pulse_us[7], 2000);
  EXPECT_EQ(e.imu1.time_us, 0U) << "no second IMU recorded, none replayed";
}

TEST(BudgetTrace, TheSecondImuTakesTheFirstOnesTime) {
  Record r;
  r.sensors.imu = {3990, 0.004F, {0.1F, -0.2F, 0.3F}, {0.2F, 0.0F, -9.81F}};
  r.sensors.imu1 = {3990, 0.004F, {0.11F, -0.21F, 0.31F}, {0.21F, 0.01F, -9.8F}};
  std::array<std::uint8_t, kRecordBytes> b{};
  encode_record(r, b);
  EXPECT_EQ(b[8 + kSensorBytes - 1], 64);  // flags: IMU 1 present
  const fw::SensorInput e = decode_record(b).sensors;
  EXPECT_EQ(e.imu1.time_us, 3990U);
  EXPECT_EQ(e.imu1.dt_s, 0.004F);
  EXPECT_EQ(e.imu1.gyro_rad_s, r.sensors.imu1.gyro_rad_s);
  EXPECT_EQ(e.imu1.accel_m_s2, r.sensors.imu1.accel_m_s2);
}

TEST(BudgetTrace, MissionItemAndParamRoundTrip) {
  fc::MissionItem m{fc::MissionCommand::LoiterTime, 100.0F, -50.0F, 40.0F, 5.0F, -60.0F, 30.0F};
  std::array<std::uint8_t, kMissionBytes> b{};
  encode_mission_item(m, b);
  EXPECT_EQ(b[0], 19);  // MAV_CMD_NAV_LOITER_TIME
  fc::MissionItem d;
  ASSERT_EQ(decode_mission_item(b, d), DecodeError::None);
  EXPECT_EQ(d.command, fc::MissionCommand::LoiterTime);
  EXPECT_EQ(d.east_m, -50.0F);
  EXPECT_EQ(d.loiter_radius_m, -60.0F);
  EXPECT_EQ(d.loiter_time_s, 30.0F);
  b[0] = 99;
  EXPECT_EQ(decode_mission_item(b, d), DecodeError::BadCommand);

  // DO_CHANGE_SPEED's speed, DO_JUMP's target and repeats, NAV_TAKEOFF's pitch.
  fc::MissionItem speed;
  speed.command = fc::MissionCommand::ChangeSpeed;
  speed.speed_m_s = 18.5F;
  encode_mission_item(speed, b);
  ASSERT_EQ(decode_mission_item(b, d), DecodeError::None);
  EXPECT_EQ(d.command, fc::MissionCommand::ChangeSpeed);
  EXPECT_EQ(d.speed_m_s, 18.5F);
  fc::MissionItem jump;
  jump.command = fc::MissionCommand::DoJump;
  jump.jump_target = 3;
  jump.jump_repeat = 65535;
  encode_mission_item(jump, b);
  EXPECT_EQ(b[0], 177);
  ASSERT_EQ(decode_mission_item(b, d), DecodeError::None);
  EXPECT_EQ(d.jump_target, 3U);
  EXPECT_EQ(d.jump_repeat, 65535U);
  fc::MissionItem takeoff;
  takeoff.command = fc::MissionCommand::Takeoff;
  takeoff.takeoff_pitch_rad = 0.25F;
  encode_mission_item(takeoff, b);
  ASSERT_EQ(decode_mission_item(b, d), DecodeError::None);
  EXPECT_EQ(d.takeoff_pitch_rad, 0.25F);

  Param p;
  p.name = {'F', 'W', '_', 'R', 'C', 'A', 'C', '_', 'E', 'N'};
  p.value = 1.0F;
  std::array<std::uint8_t, kParamBytes> pb{};
  encode_param(p, pb);
  const Param q = decode_param(pb);
  EXPECT_EQ(q.name_view(), "FW_RCAC_EN");
  EXPECT_EQ(q.value, 1.0F);
}

}  // namespace
