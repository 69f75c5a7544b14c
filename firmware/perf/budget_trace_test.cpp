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
  EXPECT_EQ(b[4], 2);  // version 2 (items with speed, take-off pitch and jumps)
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
  r.state.time_us = 3990;
  r.state.q_nb = Eigen::Quaternionf(1.0F, 0.0F, 0.0F, 0.0F);
  r.state.rates_b = {0.1F, -0.2F, 0.3F};
  r.state.pos_ned = {10.0F, 20.0F, -30.0F};
  r.state.vel_ned = {15.0F, 0.5F, -1.0F};
  r.state.accel_b = {0.2F, 0.0F, -9.81F};
  r.state.airspeed_ias = 14.5F;
  r.state.airspeed_tas = 14.75F;
  r.state.airspeed_valid = true;
  r.state.landed = true;
  r.rc.time_us = 3000;
  r.rc.channel_count = 12;  // only 8 are recorded
  r.rc.pulse_us[7] = 2000;
  std::array<std::uint8_t, kRecordBytes> b{};
  encode_record(r, b);
  EXPECT_EQ(b[0], 0xA0);  // 4000 = 0x0FA0
  EXPECT_EQ(b[1], 0x0F);
  // q.w = 1.0f = 0x3F800000 right after now_us and time_us.
  EXPECT_EQ(b[16], 0x00);
  EXPECT_EQ(b[18], 0x80);
  EXPECT_EQ(b[19], 0x3F);
  EXPECT_EQ(b[8 + 8 + 18 * 4], 3);  // flags: valid | landed
  EXPECT_EQ(b[8 + 81 + 8], 8);      // channel count clamped to kRcChannels
  const Record d = decode_record(b);
  EXPECT_EQ(d.now_us, 4000U);
  EXPECT_EQ(d.state.time_us, 3990U);
  EXPECT_EQ(d.state.q_nb.w(), 1.0F);
  EXPECT_EQ(d.state.rates_b, r.state.rates_b);
  EXPECT_EQ(d.state.pos_ned, r.state.pos_ned);
  EXPECT_EQ(d.state.vel_ned, r.state.vel_ned);
  EXPECT_EQ(d.state.accel_b, r.state.accel_b);
  EXPECT_EQ(d.state.airspeed_ias, 14.5F);
  EXPECT_EQ(d.state.airspeed_tas, 14.75F);
  EXPECT_TRUE(d.state.airspeed_valid);
  EXPECT_TRUE(d.state.landed);
  EXPECT_EQ(d.rc.time_us, 3000U);
  EXPECT_EQ(d.rc.channel_count, 8);
  EXPECT_EQ(d.rc.pulse_us[7], 2000);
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
