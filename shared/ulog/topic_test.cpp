// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>

#include "shared/ulog/topics.hpp"

namespace fc::ulog {
namespace {

TEST(TopicFormat, SizesCountedByHand) {
  // 8 (timestamp) + 4 (uint32) + 5*4 (floats) + 1 + 1 = 34.
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp;uint32_t a;float[5] b;uint8_t c;int8_t d;"),
            34U);
  // 8 + 2 + 2 + 8 + 1 + 3 = 24.
  EXPECT_EQ(
      format_payload_size("t:uint64_t timestamp;int16_t a;uint16_t b;double c;bool d;char[3] e;"),
      24U);
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp;"), 8U);
}

TEST(TopicFormat, MalformedFormatsAreRejected) {
  EXPECT_EQ(format_payload_size(""), 0U);
  EXPECT_EQ(format_payload_size("t:"), 0U);
  EXPECT_EQ(format_payload_size(":uint64_t timestamp;"), 0U);
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp"), 0U);          // no ';'
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp;quat q;"), 0U);  // nested type
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp;float[] a;"), 0U);
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp;float[0] a;"), 0U);
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp;float[2x] a;"), 0U);
  EXPECT_EQ(format_payload_size("t:uint64_t timestamp;float a b;"), 0U);
  EXPECT_EQ(format_payload_size("t:float a;uint64_t timestamp;"), 0U);
  EXPECT_EQ(format_payload_size("t:uint32_t timestamp;"), 0U);
}

TEST(Topics, TestbedTopicsAreConsistentAndNamedOnce) {
  for (std::size_t i = 0; i < kTestbedFormats.size(); ++i) {
    EXPECT_GT(format_payload_size(kTestbedFormats[i]), 0U) << kTestbedFormats[i];
    for (std::size_t j = i + 1; j < kTestbedFormats.size(); ++j) {
      EXPECT_NE(format_name(kTestbedFormats[i]), format_name(kTestbedFormats[j]));
    }
  }
}

TEST(Topics, FailureStateSerializesInFormatOrder) {
  FailureState s;
  s.timestamp = 0x1122334455667788ULL;
  s.transitions = 3;
  s.held_value = {0.25F, 0.0F, 0.0F, 0.0F, -1.0F};
  s.state_index = 7;
  s.failed_mask = 0x11;  // AIL_L and RUD
  std::array<std::uint8_t, FailureState::kSize> buf{};
  FieldWriter w{buf};
  s.serialize(w);
  const std::array<std::uint8_t, FailureState::kSize> expected{
      0x88, 0x77, 0x66, 0x55, 0x44, 0x33, 0x22, 0x11,              // timestamp
      3,    0,    0,    0,                                         // transitions
      0x00, 0x00, 0x80, 0x3E,                                      // 0.25f = 0x3E800000
      0,    0,    0,    0,    0,    0,    0,    0,    0, 0, 0, 0,  // 0, 0, 0
      0x00, 0x00, 0x80, 0xBF,                                      // -1.0f = 0xBF800000
      7,    0x11};
  EXPECT_EQ(buf, expected);
}

TEST(Topics, GeofenceResultSerializesInFormatOrder) {
  GeofenceResult g;
  g.timestamp = 0x0102030405060708ULL;
  g.geofence_violated = true;
  g.geofence_action = 3;  // GF_ACTION_RTL
  g.home_required = false;
  std::array<std::uint8_t, GeofenceResult::kSize> buf{};
  FieldWriter w{buf};
  g.serialize(w);
  const std::array<std::uint8_t, GeofenceResult::kSize> expected{0x08, 0x07, 0x06, 0x05, 0x04, 0x03,
                                                                 0x02, 0x01, 1,    3,    0};
  EXPECT_EQ(buf, expected);
  EXPECT_EQ(format_payload_size(GeofenceResult::kFormat), GeofenceResult::kSize);
}

TEST(Topics, GpsPositionSerializesIntegersFloatsAndBytesInFormatOrder) {
  VehicleGpsPosition g;
  g.timestamp = 1;
  g.lat = -2;  // 0xFFFFFFFE
  g.lon = 0x01020304;
  g.alt = 150000;     // 0x000249F0
  g.cog_rad = -1.0F;  // 0xBF800000, the last float
  g.fix_type = 3;
  g.vel_ned_valid = true;  // one byte, 1
  g.satellites_used = 10;
  std::array<std::uint8_t, VehicleGpsPosition::kSize> buf{};
  FieldWriter w{buf};
  g.serialize(w);
  const std::array<std::uint8_t, 20> head{1,    0,    0,    0,    0,    0,    0,
                                          0,    0xFE, 0xFF, 0xFF, 0xFF, 0x04, 0x03,
                                          0x02, 0x01, 0xF0, 0x49, 0x02, 0x00};
  EXPECT_TRUE(std::equal(head.begin(), head.end(), buf.begin()));
  const std::array<std::uint8_t, 7> tail{0x00, 0x00, 0x80, 0xBF, 3, 1, 10};
  EXPECT_TRUE(std::equal(tail.begin(), tail.end(), buf.end() - 7));
}

TEST(Topics, LocalPositionReferenceIsDoubleAfterTheTimestamps) {
  VehicleLocalPosition p;
  p.ref_lat = 1.0;  // 0x3FF0000000000000
  p.z_global = true;
  std::array<std::uint8_t, VehicleLocalPosition::kSize> buf{};
  FieldWriter w{buf};
  p.serialize(w);
  const std::array<std::uint8_t, 8> one{0, 0, 0, 0, 0, 0, 0xF0, 0x3F};
  EXPECT_TRUE(std::equal(one.begin(), one.end(), buf.begin() + 16));  // after two uint64
  EXPECT_EQ(buf.back(), 1U);                                          // z_global is last
}

TEST(Topics, NavStatesArePx4Values) {
  // PX4 v1.10 vehicle_status.msg: AUTO_MISSION 3, AUTO_LOITER 4, AUTO_RTL 5, TERMINATION 13,
  // STAB 15.
  EXPECT_EQ(px4_nav_state(NavState::Mission), 3U);
  EXPECT_EQ(px4_nav_state(NavState::Hold), 4U);
  EXPECT_EQ(px4_nav_state(NavState::Return), 5U);
  EXPECT_EQ(px4_nav_state(NavState::Termination), 13U);
  EXPECT_EQ(px4_nav_state(NavState::Lockdown), 13U);
  EXPECT_EQ(px4_nav_state(NavState::NoState), 13U);
  EXPECT_EQ(px4_nav_state(NavState::Stabilized), 15U);
}

}  // namespace
}  // namespace fc::ulog
