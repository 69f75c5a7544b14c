// SPDX-License-Identifier: MIT
#include "firmware/hil/gcs_server.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "firmware/app/app_config.hpp"
#include "firmware/app/param_table.hpp"
#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/param_protocol.hpp"
#include "shared/mavlink/parser.hpp"
#include "shared/mavlink/statustext.hpp"
#include "shared/mavlink/telemetry.hpp"
#include "shared/params/param_store.hpp"

namespace {

namespace mav = fc::mavlink;

/// A ground station (system 255, component 190, as QGC) talking to a server on system 1/1.
struct Bench {
  std::unique_ptr<fw::GcsMissionStore> missions = std::make_unique<fw::GcsMissionStore>();
  fc::ParamStore params{fw::kParamTable};
  fw::GcsServer server{*missions};
  mav::FrameEncoder vehicle{{1, 1}};
  mav::FrameEncoder gcs{{255, 190}};
  mav::Parser parser;
  std::vector<mav::Frame> out;  ///< every frame the server sent

  Bench() {
    server.attach_params(&params);
    server.set_config_check([](const fc::ParamStore& s) { return fw::load_app_config(s).reason; });
  }
  template <class M>
  void send(const M& m) {
    std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
    const std::size_t n = gcs.encode(m, buf);
    mav::Parser p;
    p.push(std::span<const std::uint8_t>(buf.data(), n),
           [&](const mav::Frame& f) { EXPECT_TRUE(server.handle(f, vehicle)); });
    drain();
  }
  void service(const fw::GcsVehicle& v) {
    server.service(v, vehicle);
    drain();
  }
  void drain() {
    parser.push(server.outbox(), [&](const mav::Frame& f) { out.push_back(f); });
    server.clear_outbox();
  }
  template <class M>
  std::vector<M> sent() const {
    std::vector<M> r;
    for (const mav::Frame& f : out) {
      if (f.msgid == M::kId) r.push_back(*mav::decode<M>(f));
    }
    return r;
  }
};

mav::ParamSet set_msg(std::string_view name, float wire, mav::MavParamType type) {
  mav::ParamSet s;
  s.target_system = 1;
  s.target_component = 1;
  s.param_id = mav::to_char_field<16>(name);
  s.param_value = wire;
  s.param_type = static_cast<std::uint8_t>(type);
  return s;
}

TEST(GcsServer, ListsEveryParameterAFewPerCallWithPx4Encoding) {
  Bench b;
  b.send(mav::ParamRequestList{1, 1});
  fw::GcsVehicle v;
  v.flight_started = true;  // in flight: PX4's serial rate
  for (int i = 0; i < 200 && b.sent<mav::ParamValue>().size() < fw::kParamTable.size(); ++i) {
    const std::size_t before = b.sent<mav::ParamValue>().size();
    b.service(v);
    EXPECT_LE(b.sent<mav::ParamValue>().size() - before, fw::GcsServer::kParamsPerService);
  }
  const auto values = b.sent<mav::ParamValue>();
  ASSERT_EQ(values.size(), fw::kParamTable.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const fc::ParamDef& d = fw::kParamTable[i];
    EXPECT_EQ(values[i].param_index, i);
    EXPECT_EQ(values[i].param_count, fw::kParamTable.size());
    EXPECT_EQ(mav::char_field_view(values[i].param_id), d.name);
    if (d.type == fc::ParamType::Int32) {
      EXPECT_EQ(values[i].param_type, 6);  // MAV_PARAM_TYPE_INT32, the int's bytes in the float
      EXPECT_EQ(std::bit_cast<std::int32_t>(values[i].param_value),
                static_cast<std::int32_t>(d.default_value))
          << d.name;
    } else {
      EXPECT_EQ(values[i].param_type, 9);
      EXPECT_EQ(values[i].param_value, d.default_value) << d.name;
    }
  }
  b.service(v);  // the list is done: nothing more
  EXPECT_EQ(b.sent<mav::ParamValue>().size(), fw::kParamTable.size());
}

TEST(GcsServer, ReadsByNameAndByIndex) {
  Bench b;
  mav::ParamRequestRead r;
  r.target_system = 1;
  r.param_id = mav::to_char_field<16>("NAV_DLL_ACT");
  b.send(r);
  r.param_index = 0;
  b.send(r);
  const auto v = b.sent<mav::ParamValue>();
  ASSERT_EQ(v.size(), 2U);
  EXPECT_EQ(mav::char_field_view(v[0].param_id), "NAV_DLL_ACT");
  EXPECT_EQ(mav::char_field_view(v[1].param_id), fw::kParamTable[0].name);
}

TEST(GcsServer, SetsInRangeAndAnswersARejectedValueWithTheUnchangedOne) {
  Bench b;
  b.send(set_msg("FW_R_TC", 0.5F, mav::MavParamType::Real32));
  EXPECT_FLOAT_EQ(b.params.get("FW_R_TC"), 0.5F);
  b.send(set_msg("NAV_DLL_ACT", std::bit_cast<float>(std::int32_t{2}), mav::MavParamType::Int32));
  EXPECT_EQ(b.params.get_int("NAV_DLL_ACT"), 2);
  b.send(set_msg("FW_R_TC", 50.0F, mav::MavParamType::Real32));     // out of range
  b.send(set_msg("NAV_DLL_ACT", 2.0F, mav::MavParamType::Real32));  // wrong type
  // In range, but a configuration the application does not fly (4, terminate, is not flown).
  b.send(set_msg("NAV_DLL_ACT", std::bit_cast<float>(std::int32_t{4}), mav::MavParamType::Int32));
  const auto v = b.sent<mav::ParamValue>();
  ASSERT_EQ(v.size(), 5U);
  EXPECT_FLOAT_EQ(v[0].param_value, 0.5F);
  EXPECT_EQ(std::bit_cast<std::int32_t>(v[1].param_value), 2);
  EXPECT_FLOAT_EQ(v[2].param_value, 0.5F);                      // unchanged
  EXPECT_EQ(std::bit_cast<std::int32_t>(v[3].param_value), 2);  // unchanged
  EXPECT_EQ(std::bit_cast<std::int32_t>(v[4].param_value), 2);  // unchanged
  EXPECT_EQ(b.params.get_int("NAV_DLL_ACT"), 2);
  EXPECT_EQ(b.server.stats().param_sets, 2U);
  EXPECT_EQ(b.server.stats().param_sets_rejected, 3U);
  EXPECT_EQ(b.sent<mav::Statustext>().size(), 3U);  // each rejection says why
  fw::GcsVehicle flying;
  flying.flight_started = true;
  b.service(flying);
  b.send(set_msg("FW_R_TC", 0.6F, mav::MavParamType::Real32));
  EXPECT_FLOAT_EQ(b.params.get("FW_R_TC"), 0.5F);  // read at the flight's start: not in flight
}

mav::MissionItemInt item(std::uint16_t seq, std::uint16_t cmd, std::int32_t lat, std::int32_t lon,
                         float alt) {
  mav::MissionItemInt m;
  m.seq = seq;
  m.command = cmd;
  m.target_system = 1;
  m.target_component = 1;
  m.frame = mav::mav_frame::kGlobalRelativeAltInt;
  m.x = lat;
  m.y = lon;
  m.z = alt;
  m.autocontinue = 1;
  return m;
}

void upload(Bench& b, const std::vector<mav::MissionItemInt>& items) {
  mav::MissionCount c;
  c.count = static_cast<std::uint16_t>(items.size());
  c.target_system = 1;
  b.send(c);
  for (const auto& it : items) b.send(it);
}

TEST(GcsServer, UploadsAndDownloadsAMission) {
  Bench b;
  const std::vector<mav::MissionItemInt> items{
      item(0, 22, 473977418, 85455939, 30.0F), item(1, 16, 473997418, 85455939, 30.0F),
      item(2, 16, 473997418, 85475939, 40.0F), item(3, 20, 0, 0, 0.0F)};
  upload(b, items);
  const auto req = b.sent<mav::MissionRequestInt>();
  ASSERT_EQ(req.size(), 4U);
  for (std::uint16_t i = 0; i < 4; ++i) EXPECT_EQ(req[i].seq, i);
  const auto acks = b.sent<mav::MissionAck>();
  ASSERT_EQ(acks.size(), 1U);
  EXPECT_EQ(acks[0].type, 0);  // MAV_MISSION_ACCEPTED
  EXPECT_EQ(acks[0].target_system, 255);
  ASSERT_EQ(b.missions->active().size(), 4U);
  EXPECT_EQ(b.missions->generation(), 1U);

  b.send(mav::MissionRequestList{1, 1, 0});
  const auto count = b.sent<mav::MissionCount>();
  ASSERT_EQ(count.size(), 1U);
  EXPECT_EQ(count[0].count, 4);
  for (std::uint16_t i = 0; i < 4; ++i) b.send(mav::MissionRequestInt{i, 1, 1, 0});
  const auto got = b.sent<mav::MissionItemInt>();
  ASSERT_EQ(got.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(got[i].seq, i);
    EXPECT_EQ(got[i].command, items[i].command);
    EXPECT_EQ(got[i].x, items[i].x);
    EXPECT_EQ(got[i].y, items[i].y);
    EXPECT_EQ(got[i].z, items[i].z);
    EXPECT_EQ(got[i].frame, items[i].frame);
  }
  // The active items fly about home: item 1 is 2000 degE7 of latitude north (222 m).
  fw::LocalProjection home;
  home.set_origin({473977418, 85455939, 488000});
  fc::MissionItem local;
  ASSERT_EQ(fw::to_local(b.missions->active()[1], home, local), mav::MavMissionResult::Accepted);
  EXPECT_NEAR(local.north_m, 222.4F, 0.1F);
  EXPECT_NEAR(local.east_m, 0.0F, 1e-3F);
  EXPECT_FLOAT_EQ(local.alt_m, 30.0F);
}

TEST(GcsServer, ABadMissionIsRejectedWithItsCodeAndNothingChanges) {
  Bench b;
  upload(b, {item(0, 22, 473977418, 85455939, 30.0F), item(1, 16, 473997418, 85455939, 30.0F)});
  ASSERT_EQ(b.missions->active().size(), 2U);
  const auto code_of_upload = [&b](const std::vector<mav::MissionItemInt>& items) {
    b.out.clear();
    upload(b, items);
    const auto acks = b.sent<mav::MissionAck>();
    return acks.empty() ? -1 : static_cast<int>(acks.back().type);
  };
  // NAV_LOITER_TURNS (18): PX4 v1.10 refuses it for fixed wings -> MAV_MISSION_UNSUPPORTED.
  EXPECT_EQ(code_of_upload(
                {item(0, 22, 473977418, 85455939, 30.0F), item(1, 18, 473997418, 85455939, 30.0F)}),
            3);
  mav::MissionItemInt bad_frame = item(1, 16, 473997418, 85455939, 30.0F);
  bad_frame.frame = 1;  // MAV_FRAME_LOCAL_NED
  EXPECT_EQ(code_of_upload({item(0, 22, 473977418, 85455939, 30.0F), bad_frame}), 2);
  EXPECT_EQ(code_of_upload({item(0, 22, 473977418, 85455939, -5.0F)}), 12);  // below home
  EXPECT_EQ(code_of_upload({item(0, 22, 950000000, 85455939, 30.0F)}), 10);  // latitude > 90
  mav::MissionCount huge;
  huge.count = fw::kGcsMissionCapacity + 1;
  huge.target_system = 1;
  b.out.clear();
  b.send(huge);
  ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
  EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 4);  // MAV_MISSION_NO_SPACE
  // The mission is still the first one.
  ASSERT_EQ(b.missions->active().size(), 2U);
  EXPECT_EQ(b.missions->active()[1].x, 473997418);
  EXPECT_EQ(b.missions->generation(), 1U);
  EXPECT_EQ(b.server.stats().mission_rejects, 5U);
}

TEST(GcsServer, AnUploadThatStallsBeforeTheFlightIsRequestedAFewTimesAndNeverTimesOut) {
  // Before the flight the board's clock races whenever the link is silent (an idle QEMU board
  // sleeps): a minute of it must not drop the transfer, nor flood the link with requests.
  Bench b;
  fw::GcsVehicle v;
  v.time_us = 1'000'000;
  b.service(v);
  mav::MissionCount c;
  c.count = 2;
  c.target_system = 1;
  b.send(c);
  b.send(item(0, 22, 473977418, 85455939, 30.0F));
  ASSERT_EQ(b.sent<mav::MissionRequestInt>().size(), 2U);
  v.time_us += fw::GcsServer::kMissionRetryUs;
  b.service(v);
  ASSERT_EQ(b.sent<mav::MissionRequestInt>().size(), 3U);
  EXPECT_EQ(b.sent<mav::MissionRequestInt>().back().seq, 1);
  for (int i = 0; i < 240; ++i) {  // a minute
    v.time_us += fw::GcsServer::kMissionRetryUs;
    b.service(v);
  }
  EXPECT_EQ(b.sent<mav::MissionRequestInt>().size(), 2U + fw::GcsServer::kMissionRetries);
  b.send(item(1, 16, 473997418, 85455939, 30.0F));  // late, but the transfer is still open
  ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
  EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 0);
  EXPECT_EQ(b.missions->generation(), 1U);
}

TEST(GcsServer, RepeatedItemsAreIgnoredNotAnsweredWithAnotherRequest) {
  // A repeated request crosses the item: the ground station sends it twice. Answering the repeat
  // with a request for the next item made it send that one twice as well, and so on.
  Bench b;
  mav::MissionCount c;
  c.count = 3;
  c.target_system = 1;
  b.send(c);
  const std::vector<mav::MissionItemInt> items{item(0, 22, 473977418, 85455939, 30.0F),
                                               item(1, 16, 473997418, 85455939, 30.0F),
                                               item(2, 16, 473997418, 85475939, 40.0F)};
  for (const auto& it : items) {
    b.send(it);
    b.send(it);
  }
  const auto req = b.sent<mav::MissionRequestInt>();
  ASSERT_EQ(req.size(), 3U);
  for (std::uint16_t i = 0; i < 3; ++i) EXPECT_EQ(req[i].seq, i);
  ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
  EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 0);
  EXPECT_EQ(b.server.stats().mission_repeats, 2U);  // the last repeat comes after the transfer
  EXPECT_EQ(b.missions->active().size(), 3U);
}

TEST(GcsServer, AnUploadUnfinishedWhenTheFlightStartsIsDropped) {
  Bench b;
  mav::MissionCount c;
  c.count = 2;
  c.target_system = 1;
  b.send(c);
  b.send(item(0, 22, 473977418, 85455939, 30.0F));
  fw::GcsVehicle v;
  v.flight_started = true;
  b.service(v);
  EXPECT_EQ(b.server.stats().mission_dropped, 1U);
  ASSERT_EQ(b.sent<mav::Statustext>().size(), 1U);
  b.send(item(1, 16, 473997418, 85455939, 30.0F));  // too late: no transfer any more
  EXPECT_TRUE(b.sent<mav::MissionAck>().empty());
  EXPECT_EQ(b.missions->generation(), 0U);
}

/// degE7 of latitude for `m` metres north (the projection's sphere).
std::int32_t north_e7(double m) {
  return static_cast<std::int32_t>(std::lround(m / 6'371'000.0 * 180.0 / 3.14159265358979 * 1e7));
}

std::string text_of(const mav::Statustext& t) {
  return std::string(mav::char_field_view(t.text));
}

TEST(GcsServer, AMissionIsCheckedWholeWithTheLandingParametersOfTheStore) {
  // Take-off, the approach waypoint 500 m south of the landing, NAV_LAND. With FW_LND_ANG 5 deg
  // the slope at 500 m is (500 - 4.7) tan 5 deg = 43.3 m: 40 m above the landing is on it, 60 m
  // above it is not (PX4: "adjust landing approach"); with FW_LND_ANG 8 deg (69.6 m) 60 m is.
  constexpr std::int32_t kLat = 473977418;
  constexpr std::int32_t kLon = 85455939;
  const auto landing = [&](float approach_alt) {
    return std::vector<mav::MissionItemInt>{item(0, 22, kLat, kLon, 30.0F),
                                            item(1, 16, kLat, kLon, approach_alt),
                                            item(2, 21, kLat + north_e7(500.0), kLon, 0.0F)};
  };
  Bench b;
  upload(b, landing(40.0F));
  ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
  EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 0);  // accepted: NAV_LAND with its approach
  EXPECT_EQ(b.missions->generation(), 1U);

  b.out.clear();
  upload(b, landing(60.0F));
  ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
  EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 5);  // MAV_MISSION_INVALID
  ASSERT_EQ(b.sent<mav::Statustext>().size(), 1U);
  EXPECT_EQ(text_of(b.sent<mav::Statustext>()[0]), "mission item 2: adjust landing approach");
  EXPECT_EQ(b.missions->generation(), 1U);  // nothing changed
  EXPECT_EQ(b.missions->active()[1].z, 40.0F);

  b.send(set_msg("FW_LND_ANG", 8.0F, mav::MavParamType::Real32));
  b.out.clear();
  upload(b, landing(60.0F));
  ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
  EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 0);
  EXPECT_EQ(b.missions->generation(), 2U);

  // A landing without a waypoint before it, and an item after the landing.
  b.out.clear();
  upload(b, {item(0, 21, kLat, kLon, 0.0F)});
  EXPECT_EQ(b.sent<mav::MissionAck>().back().type, 5);
  b.out.clear();
  auto after = landing(40.0F);
  after.push_back(item(3, 16, kLat, kLon, 30.0F));
  upload(b, after);
  EXPECT_EQ(b.sent<mav::MissionAck>().back().type, 5);
  EXPECT_EQ(text_of(b.sent<mav::Statustext>().back()), "mission item 3: item after land");
  EXPECT_EQ(b.missions->generation(), 2U);
}

mav::MissionItemInt do_item(std::uint16_t seq, std::uint16_t cmd, float p1, float p2) {
  mav::MissionItemInt m = item(seq, cmd, 0, 0, 0.0F);
  m.frame = mav::mav_frame::kMission;
  m.param1 = p1;
  m.param2 = p2;
  return m;
}

// DO_JUMP (177) as PX4 v1.10 takes it: MAV_FRAME_MISSION, param 1 the target's sequence number,
// param 2 the repeat count; downloaded as sent. A target out of the mission is refused with
// INVALID_PARAM1 (v1.10 would end the mission there in flight), a global frame UNSUPPORTED.
TEST(GcsServer, UploadsDoJump) {
  constexpr std::int32_t kLat = 473977418;
  constexpr std::int32_t kLon = 85455939;
  Bench b;
  upload(b, {item(0, 22, kLat, kLon, 30.0F), item(1, 16, kLat + north_e7(400.0), kLon, 30.0F),
             item(2, 16, kLat + north_e7(400.0), kLon + north_e7(400.0), 30.0F),
             do_item(3, 177, 1.0F, 2.0F)});
  ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
  EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 0);
  ASSERT_EQ(b.missions->active().size(), 4U);
  EXPECT_EQ(b.missions->local()[3].command, fc::MissionCommand::DoJump);
  EXPECT_EQ(b.missions->local()[3].jump_target, 1U);
  EXPECT_EQ(b.missions->local()[3].jump_repeat, 2U);
  EXPECT_EQ(b.missions->active()[3].param[0], 1.0F);

  const auto code_of_upload = [&b](const std::vector<mav::MissionItemInt>& items) {
    b.out.clear();
    upload(b, items);
    const auto acks = b.sent<mav::MissionAck>();
    return acks.empty() ? -1 : static_cast<int>(acks.back().type);
  };
  const auto with_jump = [&](mav::MissionItemInt j) {
    return std::vector<mav::MissionItemInt>{item(0, 22, kLat, kLon, 30.0F),
                                            item(1, 16, kLat + north_e7(400.0), kLon, 30.0F), j};
  };
  EXPECT_EQ(code_of_upload(with_jump(do_item(2, 177, 5.0F, 1.0F))), 6);  // INVALID_PARAM1
  EXPECT_EQ(text_of(b.sent<mav::Statustext>().back()), "mission item 2: jump target out of range");
  EXPECT_EQ(code_of_upload(with_jump(do_item(2, 177, 2.0F, 1.0F))), 6);   // to itself
  EXPECT_EQ(code_of_upload(with_jump(do_item(2, 177, 0.5F, 1.0F))), 6);   // not a sequence number
  EXPECT_EQ(code_of_upload(with_jump(do_item(2, 177, 1.0F, -1.0F))), 7);  // INVALID_PARAM2
  mav::MissionItemInt global = do_item(2, 177, 1.0F, 1.0F);
  global.frame = mav::mav_frame::kGlobalRelativeAltInt;
  EXPECT_EQ(code_of_upload(with_jump(global)), 3);  // UNSUPPORTED
  EXPECT_EQ(b.missions->generation(), 1U);          // nothing changed
}

// DO_CHANGE_SPEED (178), which the upload used to refuse: MAV_FRAME_MISSION, param 2 the airspeed.
TEST(GcsServer, UploadsChangeSpeed) {
  constexpr std::int32_t kLat = 473977418;
  constexpr std::int32_t kLon = 85455939;
  Bench b;
  const auto code_of_upload = [&b](mav::MissionItemInt speed) {
    b.out.clear();
    upload(b, {item(0, 22, kLat, kLon, 30.0F), speed,
               item(2, 16, kLat + north_e7(400.0), kLon, 30.0F)});
    const auto acks = b.sent<mav::MissionAck>();
    return acks.empty() ? -1 : static_cast<int>(acks.back().type);
  };
  EXPECT_EQ(code_of_upload(do_item(1, 178, 0.0F, 18.0F)), 0);
  ASSERT_EQ(b.missions->active().size(), 3U);
  EXPECT_EQ(b.missions->local()[1].command, fc::MissionCommand::ChangeSpeed);
  EXPECT_EQ(b.missions->local()[1].speed_m_s, 18.0F);
  EXPECT_EQ(b.missions->active()[1].param[1], 18.0F);          // downloaded as sent
  EXPECT_EQ(code_of_upload(do_item(1, 178, 0.0F, -1.0F)), 0);  // no change
  EXPECT_EQ(b.missions->local()[1].speed_m_s, -1.0F);
  EXPECT_EQ(code_of_upload(do_item(1, 178, 2.0F, 18.0F)), 6);  // speed type
  mav::MissionItemInt throttle = do_item(1, 178, 0.0F, -1.0F);
  throttle.param3 = 60.0F;
  EXPECT_EQ(code_of_upload(throttle), 8);  // a throttle change is not simulated
  mav::MissionItemInt global = do_item(1, 178, 0.0F, 18.0F);
  global.frame = mav::mav_frame::kGlobalRelativeAltInt;
  EXPECT_EQ(code_of_upload(global), 3);
  EXPECT_EQ(b.missions->generation(), 2U);
}

TEST(GcsServer, TheFlightsStartChecksTheMissionAboutTheRealHome) {
  // AMSL items: at upload home's height is not known (the upload puts it 1 m below the lowest
  // item, so they pass); at the start home is the first state's fix, and an item below it is
  // refused.
  fw::GcsMissionItem takeoff;
  takeoff.command = 22;
  takeoff.frame = mav::mav_frame::kGlobalInt;
  takeoff.x = 473977418;
  takeoff.y = 85455939;
  takeoff.z = 520.0F;  // m AMSL
  fw::GcsMissionItem wp = takeoff;
  wp.command = 16;
  wp.x += north_e7(300.0);
  wp.z = 530.0F;
  const std::vector<fw::GcsMissionItem> mission{takeoff, wp};
  {
    Bench b;
    std::vector<mav::MissionItemInt> up;
    for (std::uint16_t i = 0; i < 2; ++i) {
      up.push_back(item(i, mission[i].command, mission[i].x, mission[i].y, mission[i].z));
      up.back().frame = mav::mav_frame::kGlobalInt;
    }
    upload(b, up);
    ASSERT_EQ(b.sent<mav::MissionAck>().size(), 1U);
    EXPECT_EQ(b.sent<mav::MissionAck>()[0].type, 0);
  }
  std::vector<fc::MissionItem> local(fw::kGcsMissionCapacity);
  fw::LocalProjection home;
  home.set_origin({473977418, 85455939, 488000});
  fw::GcsMissionCheck c = fw::check_uploaded(mission, home, {}, local);
  EXPECT_TRUE(c.ok());
  EXPECT_NEAR(local[1].alt_m, 42.0F, 1e-3F);
  EXPECT_NEAR(local[1].north_m, 300.0F, 0.1F);
  home.set_origin({473977418, 85455939, 525000});  // home above the take-off point
  c = fw::check_uploaded(mission, home, {}, local);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.index, 0U);
  EXPECT_EQ(c.error, fc::MissionError::BadAltitude);
  EXPECT_EQ(c.result, mav::MavMissionResult::InvalidParam7);
  EXPECT_EQ(fw::short_reason(c), "below home");
  // A cleared mission is no mission (PX4: AUTO_MISSION not available).
  c = fw::check_uploaded({}, home, {}, local);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(fw::short_reason(c), "no mission items");
}

TEST(GcsServer, AMissionRefusedAtTheStartCanBeNeitherSelectedNorArmed) {
  Bench b;
  b.server.refuse_mission_start();
  EXPECT_EQ(b.server.stats().mission_refused_at_start, 1U);
  mav::CommandLong arm;
  arm.command = mav::mav_cmd::kComponentArmDisarm;
  arm.param[0] = 1.0F;
  EXPECT_EQ(b.server.on_command(arm, b.vehicle), mav::MavResult::Denied);  // in Mission
  mav::CommandLong mode;
  mode.command = mav::mav_cmd::kDoSetMode;
  mode.param = {1.0F, 4.0F, 4.0F};  // AUTO/MISSION
  EXPECT_EQ(b.server.on_command(mode, b.vehicle), mav::MavResult::Denied);
  EXPECT_FALSE(b.server.take_mode_request().has_value());
  b.drain();
  ASSERT_EQ(b.sent<mav::Statustext>().size(), 2U);  // each says why
  EXPECT_EQ(text_of(b.sent<mav::Statustext>()[0]), "arming denied: no valid mission");
  mode.param = {1.0F, 7.0F, 0.0F};  // STABILIZED: the sticks fly, no mission
  EXPECT_EQ(b.server.on_command(mode, b.vehicle), mav::MavResult::Accepted);
  EXPECT_EQ(b.server.on_command(arm, b.vehicle), mav::MavResult::Accepted);
  EXPECT_EQ(b.server.take_mode_request(), fc::FlightMode::Stabilized);
  EXPECT_EQ(b.server.take_arm_request(), true);
}

TEST(GcsServer, ModesAndArmingByCommand) {
  Bench b;
  mav::CommandLong c;
  c.command = mav::mav_cmd::kDoSetMode;
  c.param = {1.0F, 4.0F, 3.0F};  // CUSTOM_MODE_ENABLED, AUTO, LOITER
  EXPECT_EQ(b.server.on_command(c, b.vehicle), mav::MavResult::Accepted);
  EXPECT_EQ(b.server.take_mode_request(), fc::FlightMode::Hold);
  EXPECT_FALSE(b.server.take_mode_request().has_value());
  c.param = {1.0F, 7.0F, 0.0F};  // STABILIZED
  EXPECT_EQ(b.server.on_command(c, b.vehicle), mav::MavResult::Accepted);
  EXPECT_EQ(b.server.take_mode_request(), fc::FlightMode::Stabilized);
  c.param = {1.0F, 4.0F, 4.0F};
  b.server.on_command(c, b.vehicle);
  EXPECT_EQ(b.server.take_mode_request(), fc::FlightMode::Mission);
  c.param = {1.0F, 4.0F, 5.0F};
  b.server.on_command(c, b.vehicle);
  EXPECT_EQ(b.server.take_mode_request(), fc::FlightMode::Return);
  c.param = {1.0F, 4.0F, 6.0F};  // AUTO/LAND: straight ahead, as the Land failsafe
  EXPECT_EQ(b.server.on_command(c, b.vehicle), mav::MavResult::Accepted);
  EXPECT_EQ(b.server.take_mode_request(), fc::FlightMode::Land);
  c.param = {1.0F, 2.0F, 0.0F};  // ALTCTL: not flown here
  EXPECT_EQ(b.server.on_command(c, b.vehicle), mav::MavResult::Unsupported);
  EXPECT_FALSE(b.server.take_mode_request().has_value());

  fc::VehicleState airborne;
  airborne.landed = false;
  fw::GcsVehicle v;
  v.state = &airborne;
  b.service(v);
  c = {};
  c.command = mav::mav_cmd::kComponentArmDisarm;
  c.param[0] = 0.0F;
  EXPECT_EQ(b.server.on_command(c, b.vehicle), mav::MavResult::Denied);  // not in the air
  c.param[1] = 21196.0F;                                                 // forced
  EXPECT_EQ(b.server.on_command(c, b.vehicle), mav::MavResult::Accepted);
  EXPECT_EQ(b.server.take_arm_request(), false);

  // MAV_CMD_INJECT_FAILURE (420) is not a v1.10 command: the failure switch is RC's
  // (FW_AF_RC_CHAN).
  c = {};
  c.command = 420;
  c.param[1] = 1.0F;
  EXPECT_EQ(b.server.on_command(c, b.vehicle), mav::MavResult::Unsupported);
}

TEST(GcsServer, HeartbeatModesArePx4CustomModes) {
  EXPECT_EQ(fw::GcsServer::custom_mode(fc::NavState::Mission), 0x04040000U);
  EXPECT_EQ(fw::GcsServer::custom_mode(fc::NavState::Hold), 0x03040000U);
  EXPECT_EQ(fw::GcsServer::custom_mode(fc::NavState::Return), 0x05040000U);
  EXPECT_EQ(fw::GcsServer::custom_mode(fc::NavState::Stabilized), 0x00070000U);
  EXPECT_EQ(fw::GcsServer::custom_mode(fc::NavState::Termination), 0x00010000U);
  EXPECT_EQ(fw::GcsServer::base_mode(fc::NavState::Mission, true), 1 | 4 | 8 | 16 | 32 | 128);
  EXPECT_EQ(fw::GcsServer::base_mode(fc::NavState::Stabilized, false), 1 | 16 | 32 | 64);
}

TEST(GcsServer, TelemetryAtPx4RatesOnlyOnceAGroundStationSpoke) {
  Bench b;
  fc::VehicleState s;
  // Nose east (yaw 90 deg), crabbing: the track is north-east. Heading is the yaw (PX4).
  s.q_nb = Eigen::Quaternionf(Eigen::AngleAxisf(1.5707963F, Eigen::Vector3f::UnitZ()));
  s.vel_ned = {15.0F, 15.0F, -1.0F};  // climbing 1 m/s
  s.airspeed_ias = 14.0F;
  s.landed = false;
  fw::GcsVehicle v;
  v.state = &s;
  v.fix = {473977418, 85455939, 538000};
  v.home_alt_mm = 488000;
  v.armed = true;
  v.throttle = 0.6F;
  for (std::uint64_t t = 0; t < 2'000'000; t += 4000) {
    v.time_us = t;
    b.service(v);
  }
  EXPECT_TRUE(b.out.empty()) << "no ground station, no telemetry";
  b.server.on_gcs_heartbeat();
  for (std::uint64_t t = 2'000'000; t < 12'000'000; t += 4000) {
    v.time_us = t;
    b.service(v);
  }
  // 10 s at SYS_STATUS 1 Hz, ATTITUDE 15 Hz (on the 4 ms grid), GLOBAL_POSITION_INT 5, VFR_HUD 4.
  EXPECT_EQ(b.sent<mav::SysStatus>().size(), 10U);
  EXPECT_NEAR(static_cast<double>(b.sent<mav::Attitude>().size()), 150.0, 3.0);
  EXPECT_EQ(b.sent<mav::GlobalPositionInt>().size(), 50U);
  EXPECT_EQ(b.sent<mav::VfrHud>().size(), 40U);
  const auto p = b.sent<mav::GlobalPositionInt>().back();
  EXPECT_EQ(p.relative_alt, 50000);
  EXPECT_EQ(p.vy, 1500);
  EXPECT_EQ(p.hdg, 9000);  // yaw, cdeg (the track would be 4500)
  const auto h = b.sent<mav::VfrHud>().back();
  EXPECT_FLOAT_EQ(h.airspeed, 14.0F);
  EXPECT_FLOAT_EQ(h.climb, 1.0F);
  EXPECT_EQ(h.heading, 90);
  s.q_nb = Eigen::Quaternionf(Eigen::AngleAxisf(-0.5F * 3.1415926F, Eigen::Vector3f::UnitZ()));
  for (std::uint64_t t = 12'000'000; t < 12'400'000; t += 4000) {
    v.time_us = t;
    b.service(v);
  }
  EXPECT_EQ(b.sent<mav::GlobalPositionInt>().back().hdg, 27000);  // 0..35999, not negative
  EXPECT_EQ(b.sent<mav::VfrHud>().back().heading, 270);
  EXPECT_EQ(h.throttle, 60);
  EXPECT_EQ(b.server.stats().outbox_dropped, 0U);
}

}  // namespace
