// SPDX-License-Identifier: MIT
// Expected bytes are written out by hand from the ULog specification (docs.px4.io "ULog File
// Format"): 16-byte file header, then messages of {uint16 size, uint8 type, payload},
// little-endian.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string_view>
#include <vector>

#include "shared/ulog/flight_log.hpp"
#include "shared/ulog/topics.hpp"
#include "shared/ulog/ulog_writer.hpp"

namespace fc::ulog {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct MemorySink {
  Bytes bytes;
  std::size_t capacity = 1U << 20;
  static bool append(void* self, std::span<const std::uint8_t> b) {
    auto* s = static_cast<MemorySink*>(self);
    if (s->bytes.size() + b.size() > s->capacity) return false;
    s->bytes.insert(s->bytes.end(), b.begin(), b.end());
    return true;
  }
  ByteSink sink() { return {this, &MemorySink::append}; }
};

Bytes text(std::string_view s) {
  return Bytes(s.begin(), s.end());
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Bytes tail(const Bytes& all, std::size_t from) {
  return Bytes(all.begin() + static_cast<std::ptrdiff_t>(from), all.end());
}

TEST(UlogWriter, HeaderAndFlagBits) {
  MemorySink m;
  UlogWriter w{m.sink()};
  ASSERT_EQ(w.write_header(0x0102030405060708ULL), WriteError::None);
  Bytes expected{'U',  'L',  'o',  'g',  0x01, 0x12, 0x35, 0x01,  // magic, version 1
                 0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01,  // start time, us
                 40,   0,    'B'};                                // flag bits: size 40
  expected.resize(expected.size() + 40, 0);                       // no flags, no appended data
  EXPECT_EQ(m.bytes, expected);
  EXPECT_EQ(w.stats().bytes, expected.size());
  EXPECT_EQ(w.stats().messages, 1U);
}

TEST(UlogWriter, InfoParameterFormatSubscriptionDataLogSync) {
  MemorySink m;
  UlogWriter w{m.sink()};
  ASSERT_EQ(w.write_header(0), WriteError::None);
  std::size_t mark = m.bytes.size();

  // 'I': key_len, key "char[6] sys_name" (16 bytes), value "fwfail": size 1 + 16 + 6 = 23.
  ASSERT_EQ(w.write_info_string("sys_name", "fwfail"), WriteError::None);
  EXPECT_EQ(tail(m.bytes, mark), cat({{23, 0, 'I', 16}, text("char[6] sys_name"), text("fwfail")}));
  mark = m.bytes.size();

  // 'P' float: key "float FW_RR_P" (13 bytes), value 0.5f = 0x3F000000: size 1 + 13 + 4 = 18.
  ASSERT_EQ(w.write_parameter_float("FW_RR_P", 0.5F), WriteError::None);
  EXPECT_EQ(tail(m.bytes, mark),
            cat({{18, 0, 'P', 13}, text("float FW_RR_P"), {0x00, 0x00, 0x00, 0x3F}}));
  mark = m.bytes.size();

  // 'P' int32: key "int32_t SYS_AUTOSTART" (21 bytes), -2 = 0xFFFFFFFE.
  ASSERT_EQ(w.write_parameter_int32("SYS_AUTOSTART", -2), WriteError::None);
  EXPECT_EQ(tail(m.bytes, mark),
            cat({{26, 0, 'P', 21}, text("int32_t SYS_AUTOSTART"), {0xFE, 0xFF, 0xFF, 0xFF}}));
  mark = m.bytes.size();

  // 'F': the format text itself.
  ASSERT_EQ(w.write_format<VehicleAttitude>(), WriteError::None);
  const std::string_view f = VehicleAttitude::kFormat;
  EXPECT_EQ(tail(m.bytes, mark), cat({{static_cast<std::uint8_t>(f.size()), 0, 'F'}, text(f)}));
  mark = m.bytes.size();

  // 'A': multi_id 1, msg_id 0, name: size 3 + 16 = 19.
  std::uint16_t id = 99;
  ASSERT_EQ(w.add_subscription<VehicleAttitude>(1, id), WriteError::None);
  EXPECT_EQ(id, 0);
  EXPECT_EQ(tail(m.bytes, mark), cat({{19, 0, 'A', 1, 0, 0}, text("vehicle_attitude")}));
  mark = m.bytes.size();

  // 'D': msg_id, timestamp 1000 us, q = (1.0, -2.0, 0.5, 1.0): size 2 + 24 = 26.
  VehicleAttitude a;
  a.timestamp = 1000;
  a.q = {1.0F, -2.0F, 0.5F, 1.0F};
  ASSERT_EQ(w.write(id, a), WriteError::None);
  EXPECT_EQ(tail(m.bytes, mark), cat({{26, 0, 'D', 0, 0},
                                      {0xE8, 0x03, 0, 0, 0, 0, 0, 0},
                                      {0x00, 0x00, 0x80, 0x3F},
                                      {0x00, 0x00, 0x00, 0xC0},
                                      {0x00, 0x00, 0x00, 0x3F},
                                      {0x00, 0x00, 0x80, 0x3F}}));
  mark = m.bytes.size();

  // 'L': level as ASCII digit ('4' = warning), timestamp, text: size 1 + 8 + 2 = 11.
  ASSERT_EQ(w.write_log(LogLevel::Warning, 258, "hi"), WriteError::None);
  EXPECT_EQ(tail(m.bytes, mark),
            cat({{11, 0, 'L', '4', 0x02, 0x01, 0, 0, 0, 0, 0, 0}, text("hi")}));
  mark = m.bytes.size();

  ASSERT_EQ(w.write_sync(), WriteError::None);
  EXPECT_EQ(tail(m.bytes, mark),
            (Bytes{8, 0, 'S', 0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12}));
  EXPECT_EQ(w.stats().rejected, 0U);
}

TEST(UlogWriter, RefusesBadOrderAndBadInputWithoutWriting) {
  MemorySink m;
  UlogWriter w{m.sink()};
  std::uint16_t id = 0;
  EXPECT_EQ(w.write_format<Airspeed>(), WriteError::NotStarted);
  ASSERT_EQ(w.write_header(0), WriteError::None);
  EXPECT_EQ(w.write_header(0), WriteError::AlreadyStarted);
  EXPECT_EQ(w.write_format("no_colon"), WriteError::BadFormat);
  EXPECT_EQ(w.write_format("x:float a;"), WriteError::BadFormat);  // timestamp must come first
  EXPECT_EQ(w.write_info_string("bad name", "v"), WriteError::BadName);
  EXPECT_EQ(w.add_subscription("airspeed", 0, id), WriteError::UnknownFormat);
  ASSERT_EQ(w.write_format<Airspeed>(), WriteError::None);
  EXPECT_EQ(w.write_format<Airspeed>(), WriteError::DuplicateFormat);
  EXPECT_EQ(w.write_data(0, Bytes(24)), WriteError::UnknownSubscription);
  ASSERT_EQ(w.add_subscription<Airspeed>(0, id), WriteError::None);
  EXPECT_EQ(w.write_data(id, Bytes(23)), WriteError::WrongSize);
  EXPECT_EQ(w.write_data(static_cast<std::uint16_t>(id + 1), Bytes(24)),
            WriteError::UnknownSubscription);
  EXPECT_EQ(w.write_parameter_float("FW_RR_P", 1.0F), WriteError::DefinitionsClosed);
  EXPECT_EQ(w.write_format<VehicleAttitude>(), WriteError::DefinitionsClosed);
  const std::size_t before = m.bytes.size();
  EXPECT_EQ(w.write_data(id, Bytes(24)), WriteError::None);
  EXPECT_EQ(m.bytes.size(), before + 3 + 2 + 24);
  EXPECT_EQ(w.stats().rejected, 12U);
}

TEST(UlogWriter, SinkFailureStopsTheWriter) {
  MemorySink m;
  m.capacity = 100;  // header (16) + flag bits (43) fit; a long format does not
  UlogWriter w{m.sink()};
  ASSERT_EQ(w.write_header(0), WriteError::None);
  EXPECT_EQ(w.write_format<FailureState>(), WriteError::SinkFailed);
  EXPECT_TRUE(w.failed());
  EXPECT_EQ(w.stats().sink_failures, 1U);
  EXPECT_EQ(w.write_sync(), WriteError::SinkFailed);
  EXPECT_EQ(w.stats().sink_failures, 1U);
  UlogWriter none{ByteSink{}};
  EXPECT_EQ(none.write_header(0), WriteError::NoSink);
}

TEST(FlightLog, SubscribesEveryTopicAndRoutesInstances) {
  MemorySink m;
  FlightLog log{m.sink()};
  FlightLogInfo info;
  info.ver_sw = "abc123";
  info.rcac_channels = 2;
  ASSERT_EQ(log.begin(5, info, nullptr), WriteError::None);
  // 4 info (sys_name, ver_hw, ver_sw, time_ref_utc; no sys_uuid), the formats, and subscriptions.
  EXPECT_EQ(log.log(ActuatorOutputs{}), WriteError::None);
  RcacStatus r;
  r.channel = 1;
  EXPECT_EQ(log.log(r), WriteError::None);
  r.channel = 2;  // only two channels subscribed
  EXPECT_EQ(log.log(r), WriteError::UnknownSubscription);
  EXPECT_EQ(log.log(VehicleAttitude{}), WriteError::None);
  EXPECT_EQ(log.log(VehicleStatus{}), WriteError::None);
  EXPECT_EQ(log.log(GeofenceResult{}), WriteError::None);
  // header, 4 info, 16 formats, 15 topics + 2 RCAC channels subscribed, 5 data messages
  EXPECT_EQ(log.writer().stats().messages, 1U + 4U + 16U + 17U + 5U);
  EXPECT_EQ(log.writer().stats().rejected, 0U);
}

TEST(FlightLog, LogsPx4InfoKeys) {
  MemorySink m;
  FlightLog log{m.sink()};
  FlightLogInfo info;
  info.ver_sw = "0.1.0";
  info.sys_uuid = "0001";
  info.time_ref_utc = -7200;
  ASSERT_EQ(log.begin(0, info, nullptr), WriteError::None);
  const auto find = [&](const Bytes& needle) {
    return std::search(m.bytes.begin(), m.bytes.end(), needle.begin(), needle.end()) !=
           m.bytes.end();
  };
  // 'I' messages with PX4 v1.10's keys and types; time_ref_utc -7200 = 0xFFFFE3E0.
  EXPECT_TRUE(find(cat({{'I', 14}, text("char[5] ver_sw"), text("0.1.0")})));
  EXPECT_TRUE(find(cat({{'I', 16}, text("char[4] sys_uuid"), text("0001")})));
  EXPECT_TRUE(find(cat({{'I', 20}, text("int32_t time_ref_utc"), {0xE0, 0xE3, 0xFF, 0xFF}})));
}

}  // namespace
}  // namespace fc::ulog
