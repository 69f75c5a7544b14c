// SPDX-License-Identifier: MIT
// Known-good frames and CRC_EXTRA values derived by hand from the MAVLink specification.
//
// How the expected bytes were made: the header and payload bytes are written out field by field
// from the wire layout (little-endian, fields sorted by size, extensions last); the checksums were
// computed outside this code base with a bit-serial reflected CRC-16 (poly 0x8408, init 0xFFFF, no
// final xor), over bytes 1..end-of-payload followed by the message's CRC_EXTRA. CRC_EXTRA itself is
// recomputed here from the common.xml field list (name, then "type name " of every base field, plus
// the array length byte for arrays; low byte xor high byte), so a wrong constant or field order
// fails.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "shared/mavlink/crc_x25.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/message_catalog.hpp"
#include "shared/mavlink/parser.hpp"
#include "shared/mavlink/set_message_interval.hpp"

namespace fc::mavlink {
namespace {

struct FieldDef {
  std::string_view type;
  std::string_view name;
  std::uint8_t array_length = 0;
};

std::uint8_t crc_extra_of(std::string_view msg_name, const std::vector<FieldDef>& base_fields) {
  CrcX25 crc;
  auto add_word = [&](std::string_view s) {
    for (char c : s) crc.add(static_cast<std::uint8_t>(c));
    crc.add(static_cast<std::uint8_t>(' '));
  };
  add_word(msg_name);
  for (const FieldDef& f : base_fields) {
    add_word(f.type);
    add_word(f.name);
    if (f.array_length != 0) crc.add(f.array_length);
  }
  return static_cast<std::uint8_t>((crc.value() & 0xFFU) ^ (crc.value() >> 8));
}

TEST(CrcX25, CheckValueAndOneByte) {
  CrcX25 c;
  EXPECT_EQ(c.value(), 0xFFFF);
  // One byte 0x00 by hand: tmp = 0x00 ^ 0xFF = 0xFF; tmp ^= tmp<<4 (8-bit) -> 0xFF ^ 0xF0 = 0x0F;
  // crc = 0x00FF ^ 0x0F00 ^ 0x0078 ^ 0x0000 = 0x0F87.
  c.add(std::uint8_t{0x00});
  EXPECT_EQ(c.value(), 0x0F87);
}

TEST(CrcExtra, MatchesCommonXmlFieldLists) {
  EXPECT_EQ(Heartbeat::kCrcExtra, crc_extra_of("HEARTBEAT", {{"uint32_t", "custom_mode"},
                                                             {"uint8_t", "type"},
                                                             {"uint8_t", "autopilot"},
                                                             {"uint8_t", "base_mode"},
                                                             {"uint8_t", "system_status"},
                                                             {"uint8_t", "mavlink_version"}}));
  EXPECT_EQ(HilSensor::kCrcExtra, crc_extra_of("HIL_SENSOR", {{"uint64_t", "time_usec"},
                                                              {"float", "xacc"},
                                                              {"float", "yacc"},
                                                              {"float", "zacc"},
                                                              {"float", "xgyro"},
                                                              {"float", "ygyro"},
                                                              {"float", "zgyro"},
                                                              {"float", "xmag"},
                                                              {"float", "ymag"},
                                                              {"float", "zmag"},
                                                              {"float", "abs_pressure"},
                                                              {"float", "diff_pressure"},
                                                              {"float", "pressure_alt"},
                                                              {"float", "temperature"},
                                                              {"uint32_t", "fields_updated"}}));
  EXPECT_EQ(HilGps::kCrcExtra, crc_extra_of("HIL_GPS", {{"uint64_t", "time_usec"},
                                                        {"int32_t", "lat"},
                                                        {"int32_t", "lon"},
                                                        {"int32_t", "alt"},
                                                        {"uint16_t", "eph"},
                                                        {"uint16_t", "epv"},
                                                        {"uint16_t", "vel"},
                                                        {"int16_t", "vn"},
                                                        {"int16_t", "ve"},
                                                        {"int16_t", "vd"},
                                                        {"uint16_t", "cog"},
                                                        {"uint8_t", "fix_type"},
                                                        {"uint8_t", "satellites_visible"}}));
  EXPECT_EQ(HilStateQuaternion::kCrcExtra,
            crc_extra_of("HIL_STATE_QUATERNION", {{"uint64_t", "time_usec"},
                                                  {"float", "attitude_quaternion", 4},
                                                  {"float", "rollspeed"},
                                                  {"float", "pitchspeed"},
                                                  {"float", "yawspeed"},
                                                  {"int32_t", "lat"},
                                                  {"int32_t", "lon"},
                                                  {"int32_t", "alt"},
                                                  {"int16_t", "vx"},
                                                  {"int16_t", "vy"},
                                                  {"int16_t", "vz"},
                                                  {"uint16_t", "ind_airspeed"},
                                                  {"uint16_t", "true_airspeed"},
                                                  {"int16_t", "xacc"},
                                                  {"int16_t", "yacc"},
                                                  {"int16_t", "zacc"}}));
  EXPECT_EQ(HilActuatorControls::kCrcExtra,
            crc_extra_of("HIL_ACTUATOR_CONTROLS", {{"uint64_t", "time_usec"},
                                                   {"uint64_t", "flags"},
                                                   {"float", "controls", 16},
                                                   {"uint8_t", "mode"}}));
  EXPECT_EQ(CommandLong::kCrcExtra, crc_extra_of("COMMAND_LONG", {{"float", "param1"},
                                                                  {"float", "param2"},
                                                                  {"float", "param3"},
                                                                  {"float", "param4"},
                                                                  {"float", "param5"},
                                                                  {"float", "param6"},
                                                                  {"float", "param7"},
                                                                  {"uint16_t", "command"},
                                                                  {"uint8_t", "target_system"},
                                                                  {"uint8_t", "target_component"},
                                                                  {"uint8_t", "confirmation"}}));
  EXPECT_EQ(CommandAck::kCrcExtra,
            crc_extra_of("COMMAND_ACK", {{"uint16_t", "command"}, {"uint8_t", "result"}}));
  EXPECT_EQ(Statustext::kCrcExtra,
            crc_extra_of("STATUSTEXT", {{"uint8_t", "severity"}, {"char", "text", 50}}));
  EXPECT_EQ(NamedValueFloat::kCrcExtra,
            crc_extra_of("NAMED_VALUE_FLOAT",
                         {{"uint32_t", "time_boot_ms"}, {"float", "value"}, {"char", "name", 10}}));

  // The RC messages have long runs of channels; build their lists programmatically.
  std::vector<FieldDef> rc{{"uint32_t", "time_boot_ms"}};
  static constexpr std::array<std::string_view, 18> kChan{
      "chan1_raw",  "chan2_raw",  "chan3_raw",  "chan4_raw",  "chan5_raw",  "chan6_raw",
      "chan7_raw",  "chan8_raw",  "chan9_raw",  "chan10_raw", "chan11_raw", "chan12_raw",
      "chan13_raw", "chan14_raw", "chan15_raw", "chan16_raw", "chan17_raw", "chan18_raw"};
  for (auto c : kChan) rc.push_back({"uint16_t", c});
  rc.push_back({"uint8_t", "chancount"});
  rc.push_back({"uint8_t", "rssi"});
  EXPECT_EQ(RcChannels::kCrcExtra, crc_extra_of("RC_CHANNELS", rc));
  std::vector<FieldDef> hil_rc{{"uint64_t", "time_usec"}};
  for (std::size_t i = 0; i < 12; ++i) hil_rc.push_back({"uint16_t", kChan[i]});
  hil_rc.push_back({"uint8_t", "rssi"});
  EXPECT_EQ(HilRcInputsRaw::kCrcExtra, crc_extra_of("HIL_RC_INPUTS_RAW", hil_rc));
}

TEST(CrcExtra, CatalogueAgreesWithReferenceTable) {
  // MAVLink's common.xml (the dialect PX4 v1.10 builds): id, CRC_EXTRA, full length.
  struct Row {
    std::uint32_t id;
    std::uint8_t extra;
    std::uint8_t len;
  };
  for (Row r :
       {Row{0, 50, 9}, Row{65, 118, 42}, Row{76, 152, 33}, Row{77, 143, 10}, Row{92, 54, 33},
        Row{93, 47, 81}, Row{107, 108, 65}, Row{113, 124, 39}, Row{115, 4, 64}, Row{251, 170, 18},
        Row{253, 83, 54},
        // The ground-station messages (values as node-mavlink's mavlink-mappings has
        // them; SYS_STATUS without the MAVLink 2 extended sensor masks, MISSION_COUNT and
        // MISSION_ACK with opaque_id).
        Row{1, 124, 31}, Row{20, 214, 20}, Row{21, 159, 2}, Row{22, 220, 25}, Row{23, 168, 23},
        Row{30, 39, 28}, Row{33, 104, 28}, Row{40, 230, 5}, Row{43, 132, 3}, Row{44, 221, 9},
        Row{45, 232, 3}, Row{47, 153, 8}, Row{51, 196, 5}, Row{73, 38, 38}, Row{74, 20, 20}}) {
    const MessageInfo* m = find_message(r.id);
    ASSERT_NE(m, nullptr) << r.id;
    EXPECT_EQ(m->crc_extra, r.extra) << r.id;
    EXPECT_EQ(m->length, r.len) << r.id;
  }
  EXPECT_EQ(find_message(2), nullptr);  // SYSTEM_TIME: not used here
  EXPECT_EQ(find_message(0xFFFFFF), nullptr);
}

TEST(FrameEncoder, HeartbeatMatchesHandBuiltFrame) {
  Heartbeat hb;
  hb.type = 1;           // MAV_TYPE_FIXED_WING
  hb.autopilot = 12;     // MAV_AUTOPILOT_PX4
  hb.base_mode = 0xA0;   // SAFETY_ARMED | HIL_ENABLED
  hb.system_status = 4;  // MAV_STATE_ACTIVE
  const std::array<std::uint8_t, 21> expected{
      0xFD, 0x09, 0x00, 0x00, 0x2A, 0x01, 0x01, 0x00, 0x00,
      0x00,                                                  // magic len flags seq=42 sys comp id
      0x00, 0x00, 0x00, 0x00, 0x01, 0x0C, 0xA0, 0x04, 0x03,  // custom_mode, type..version
      0x02, 0x1C};                                           // CRC 0x1C02, little-endian
  std::array<std::uint8_t, kMaxFrameLength> out{};
  const std::size_t n = encode_frame(
      Heartbeat::kId, Heartbeat::kCrcExtra,
      [&] {
        std::array<std::uint8_t, 9> p{};
        PayloadWriter w{p};
        encode_payload(hb, w);
        return p;
      }(),
      42, LinkAddress{1, 1}, out);
  ASSERT_EQ(n, expected.size());
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], expected[i]) << "byte " << i;
}

TEST(FrameEncoder, TrimsTrailingZerosAndReceiverZeroFills) {
  // COMMAND_ACK command=511 result=ACCEPTED, all extensions zero: payload FF 01 00 ... trims to FF
  // 01. Its CRC (0xC4FD) contains the v2 magic byte, which the parser must not mistake for a frame
  // start.
  FrameEncoder enc{LinkAddress{255, 190}};
  for (int i = 0; i < 7; ++i) {
    std::array<std::uint8_t, kMaxFrameLength> scratch{};
    (void)enc.encode(Heartbeat{}, scratch);  // advance seq to 7
  }
  CommandAck ack;
  ack.command = 511;
  std::array<std::uint8_t, kMaxFrameLength> out{};
  const std::size_t n = enc.encode(ack, out);
  const std::array<std::uint8_t, 14> expected{0xFD, 0x02, 0x00, 0x00, 0x07, 0xFF, 0xBE,
                                              0x4D, 0x00, 0x00, 0xFF, 0x01, 0xFD, 0xC4};
  ASSERT_EQ(n, expected.size());
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], expected[i]) << "byte " << i;

  Parser p;
  const Frame* got = nullptr;
  for (std::size_t i = 0; i < n; ++i) got = p.push(out[i]);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->payload_length, 2);
  EXPECT_EQ(got->seq, 7);
  EXPECT_EQ(got->source.system_id, 255);
  EXPECT_EQ(got->source.component_id, 190);
  const auto back = decode<CommandAck>(*got);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->command, 511);
  EXPECT_EQ(back->result, 0);
  EXPECT_EQ(back->result_param2, 0);
  EXPECT_FALSE(decode<Heartbeat>(*got).has_value());
}

TEST(FrameEncoder, AllZeroPayloadKeepsOneByte) {
  std::array<std::uint8_t, kMaxFrameLength> out{};
  FrameEncoder enc{LinkAddress{}};
  const std::size_t n = enc.encode(HilActuatorControls{}, out);
  EXPECT_EQ(n, kHeaderLengthV2 + 1 + kChecksumLength);
  EXPECT_EQ(out[1], 1);
}

TEST(FrameEncoder, RefusesTooSmallBuffer) {
  FrameEncoder enc{LinkAddress{}};
  std::array<std::uint8_t, 20> small{};
  HilSensor s;
  s.id = 1;  // forces the full 65-byte payload
  EXPECT_EQ(enc.encode(s, small), 0U);
  EXPECT_EQ(enc.next_sequence(), 0);  // a failed encode does not consume a sequence number
}

TEST(Parser, AcceptsHandBuiltV1Heartbeat) {
  // v1: FE len seq sys comp msgid payload crc; CRC over bytes 1..payload end plus CRC_EXTRA 50.
  const std::array<std::uint8_t, 17> v1{0xFE, 0x09, 0x05, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00,
                                        0x00, 0x01, 0x0C, 0xA0, 0x04, 0x03, 0x3F, 0x5D};
  Parser p;
  const Frame* got = nullptr;
  for (auto b : v1) got = p.push(b);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->version, 1);
  EXPECT_EQ(got->seq, 5);
  const auto hb = decode<Heartbeat>(*got);
  ASSERT_TRUE(hb.has_value());
  EXPECT_EQ(hb->autopilot, 12);
  EXPECT_EQ(hb->base_mode, 0xA0);
  EXPECT_EQ(p.stats().frames_v1, 1U);
  EXPECT_EQ(p.stats().garbage_bytes, 0U);
}

template <Message M>
M round_trip(const M& m) {
  FrameEncoder enc{LinkAddress{1, 1}};
  std::array<std::uint8_t, kMaxFrameLength> out{};
  const std::size_t n = enc.encode(m, out);
  EXPECT_GT(n, 0U);
  Parser p;
  const Frame* got = nullptr;
  for (std::size_t i = 0; i < n; ++i) got = p.push(out[i]);
  EXPECT_NE(got, nullptr);
  if (got == nullptr) return M{};
  auto d = decode<M>(*got);
  EXPECT_TRUE(d.has_value());
  return d.value_or(M{});
}

TEST(RoundTrip, EveryMessageKeepsEveryField) {
  HilSensor s;
  s.time_usec = 0x0102030405060708ULL;
  s.xacc = -9.5F;
  s.zgyro = 0.125F;
  s.temperature = 21.0F;
  s.fields_updated = kHilSensorAllFields;
  s.id = 2;
  const HilSensor s2 = round_trip(s);
  EXPECT_EQ(s2.time_usec, s.time_usec);
  EXPECT_EQ(s2.xacc, s.xacc);
  EXPECT_EQ(s2.zgyro, s.zgyro);
  EXPECT_EQ(s2.temperature, s.temperature);
  EXPECT_EQ(s2.fields_updated, s.fields_updated);
  EXPECT_EQ(s2.id, 2);

  HilGps g;
  g.lat = -473977418;
  g.lon = 85455939;
  g.alt = 488000;
  g.vn = -1234;
  g.yaw = 35999;
  const HilGps g2 = round_trip(g);
  EXPECT_EQ(g2.lat, g.lat);
  EXPECT_EQ(g2.lon, g.lon);
  EXPECT_EQ(g2.vn, g.vn);
  EXPECT_EQ(g2.yaw, g.yaw);
  EXPECT_EQ(g2.eph, 0xFFFF);

  HilStateQuaternion q;
  q.attitude_quaternion = {0.5F, -0.5F, 0.5F, -0.5F};
  q.vz = -300;
  q.zacc = -1000;
  const HilStateQuaternion q2 = round_trip(q);
  EXPECT_EQ(q2.attitude_quaternion, q.attitude_quaternion);
  EXPECT_EQ(q2.vz, -300);
  EXPECT_EQ(q2.zacc, -1000);

  RcChannels rc;
  rc.chan_raw[7] = 2000;
  rc.chan_raw[17] = 1000;
  rc.chancount = 18;
  const RcChannels rc2 = round_trip(rc);
  EXPECT_EQ(rc2.chan_raw, rc.chan_raw);
  EXPECT_EQ(rc2.chancount, 18);

  HilRcInputsRaw hr;
  hr.chan_raw[11] = 1999;
  EXPECT_EQ(round_trip(hr).chan_raw, hr.chan_raw);

  HilActuatorControls a;
  a.controls[15] = -1.0F;
  a.mode = 129;
  a.flags = 1;
  const HilActuatorControls a2 = round_trip(a);
  EXPECT_EQ(a2.controls, a.controls);
  EXPECT_EQ(a2.mode, 129);

  Statustext t;
  t.severity = static_cast<std::uint8_t>(MavSeverity::Warning);
  t.text = to_char_field<Statustext::kTextLength>("failure: AIL_L stuck");
  EXPECT_EQ(char_field_view(round_trip(t).text), "failure: AIL_L stuck");

  NamedValueFloat nv;
  nv.name = to_char_field<NamedValueFloat::kNameLength>("rcac_z_rollX");  // truncated to 10
  nv.value = 3.25F;
  const NamedValueFloat nv2 = round_trip(nv);
  EXPECT_EQ(char_field_view(nv2.name), "rcac_z_rol");
  EXPECT_EQ(nv2.value, 3.25F);
}

TEST(SetMessageInterval, RoundTripsThroughCommandLong) {
  const SetMessageInterval req{HilStateQuaternion::kId, 5000, 1, 1};
  const CommandLong c = round_trip(req.to_command());
  EXPECT_EQ(c.command, 511);
  EXPECT_EQ(c.param[0], 115.0F);
  EXPECT_EQ(c.param[1], 5000.0F);
  const auto back = SetMessageInterval::from_command(c);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->message_id, 115U);
  EXPECT_EQ(back->interval_us, 5000);

  CommandLong bad = c;
  bad.param[0] = 1.5F;  // not a message id
  EXPECT_FALSE(SetMessageInterval::from_command(bad).has_value());
  bad = c;
  bad.param[1] = -2.0F;  // below "disable"
  EXPECT_FALSE(SetMessageInterval::from_command(bad).has_value());
  bad = c;
  bad.command = 400;
  EXPECT_FALSE(SetMessageInterval::from_command(bad).has_value());
}

}  // namespace
}  // namespace fc::mavlink
