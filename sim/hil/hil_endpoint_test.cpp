// SPDX-License-Identifier: MIT
// The simulator's HIL endpoint against a misbehaving peer on a host socket: a reset connection,
// a STATUSTEXT flood and spoofed failure texts, silence, duplicate and stale replies. Every
// check is on counts (waits, frames, events), never on how long something took.
#include "sim/hil/hil_endpoint.hpp"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "firmware/hil/hil_sensor_input.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/heartbeat.hpp"
#include "shared/mavlink/hil_actuator_controls.hpp"
#include "shared/mavlink/hil_gps.hpp"
#include "shared/mavlink/hil_sensor.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"
#include "shared/mavlink/mav_enums.hpp"
#include "shared/mavlink/named_value_float.hpp"
#include "shared/mavlink/rc_channels.hpp"
#include "shared/mavlink/statustext.hpp"

namespace {

namespace mav = fc::mavlink;
using sim::hil::HilEndpoint;
using sim::hil::HilEndpointConfig;
using sim::hil::SocketPort;

template <class M>
std::vector<std::uint8_t> frame(const M& m, mav::FrameEncoder& enc) {
  std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
  const std::size_t n = enc.encode(m, buf);
  return {buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n)};
}

std::vector<std::uint8_t> reply(std::uint64_t t_us, mav::FrameEncoder& enc, float throttle = 0.5F) {
  mav::HilActuatorControls a;
  a.time_usec = t_us;
  a.flags = 1;
  a.controls[3] = throttle;
  return frame(a, enc);
}

std::vector<std::uint8_t> text(std::string_view s, mav::FrameEncoder& enc,
                               mav::MavSeverity sev = mav::MavSeverity::Warning) {
  mav::Statustext t;
  t.severity = static_cast<std::uint8_t>(sev);
  std::copy_n(s.begin(), std::min(s.size(), t.text.size()), t.text.begin());
  return frame(t, enc);
}

void put(SocketPort& p, const std::vector<std::uint8_t>& bytes) {
  ASSERT_EQ(p.write(bytes), bytes.size());
}

/// Fast time-outs: the peer here answers at once or never; the tests count, they do not time.
HilEndpointConfig quick() {
  HilEndpointConfig c;
  c.reply_timeout_ms = 200;
  c.first_reply_timeout_ms = 200;
  return c;
}

class HilEndpointTest : public ::testing::Test {
 protected:
  std::pair<SocketPort, SocketPort> ends_ = SocketPort::pair();
  SocketPort& sim_ = ends_.first;
  SocketPort& fw_ = ends_.second;
  mav::FrameEncoder enc_{{1, 1}};
  fc::VehicleState state_{};
  hal::RcFrame rc_{};
};

TEST_F(HilEndpointTest, RepliesAreTakenOnceDuplicatesAndStaleOnesCounted) {
  HilEndpoint ep(sim_, quick());
  put(fw_, reply(0, enc_));
  put(fw_, reply(0, enc_));  // the same reply twice in one read
  EXPECT_EQ(ep.tick(0, state_, rc_)[fc::Actuator::Thr], 0.5F);
  put(fw_, reply(0, enc_));     // a late duplicate
  put(fw_, reply(2000, enc_));  // stale: a step never answered in time (pretend)
  put(fw_, reply(9000, enc_));  // a time never sent
  put(fw_, reply(4000, enc_, 0.7F));
  EXPECT_EQ(ep.tick(4000, state_, rc_)[fc::Actuator::Thr], 0.7F);
  const auto& st = ep.stats();
  EXPECT_EQ(st.steps, 2U);
  EXPECT_EQ(st.replies, 2U);
  EXPECT_EQ(st.duplicate_replies, 2U);
  EXPECT_EQ(st.stale_replies, 1U);
  EXPECT_EQ(st.rejected_replies, 1U);
  EXPECT_EQ(st.timeouts, 0U);
  EXPECT_FALSE(ep.link_lost());
}

TEST_F(HilEndpointTest, SilentPeerEndsTheFlightAfterTheFirstWait) {
  // Before: three first-reply waits (3 x 30 s) whatever --reply-timeout said.
  HilEndpoint ep(sim_, quick());
  std::vector<std::string> notices;
  ep.set_notice([&](const std::string& s) { notices.push_back(s); });
  ep.tick(0, state_, rc_);
  EXPECT_TRUE(ep.link_lost());
  EXPECT_EQ(ep.loss(), sim::hil::LinkLoss::NoFirstReply);
  EXPECT_EQ(ep.stats().timeouts, 1U);
  ASSERT_EQ(notices.size(), 1U);
  EXPECT_NE(notices[0].find("step 1 (t=0.000 s): no actuator reply within 200 ms"),
            std::string::npos)
      << notices[0];
  EXPECT_FALSE(ep.shutdown());  // no wait for an ack from a peer that is not there
  EXPECT_NE(ep.loss_text().find("no answer to the first state within 200 ms"), std::string::npos);
}

TEST_F(HilEndpointTest, PeerThatStopsIsLostAfterTheConfiguredTimeouts) {
  HilEndpoint ep(sim_, quick());
  put(fw_, reply(0, enc_));
  ep.tick(0, state_, rc_);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_FALSE(ep.link_lost()) << k;
    ep.tick(static_cast<std::uint64_t>(k) * 4000, state_, rc_);
  }
  EXPECT_EQ(ep.loss(), sim::hil::LinkLoss::Timeouts);
  EXPECT_EQ(ep.stats().timeouts, 3U);
}

TEST_F(HilEndpointTest, ClosedOrResetPeerIsALostLinkNotASignal) {
  HilEndpoint ep(sim_, quick());
  put(fw_, reply(0, enc_));
  ep.tick(0, state_, rc_);
  fw_ = SocketPort();  // the peer goes away: writes to it would raise SIGPIPE
  for (int k = 1; k <= 3; ++k) ep.tick(static_cast<std::uint64_t>(k) * 4000, state_, rc_);
  EXPECT_TRUE(ep.link_lost());
  EXPECT_EQ(ep.loss(), sim::hil::LinkLoss::Closed);
  EXPECT_EQ(ep.stats().timeouts, 0U) << "a closed link is not waited for";
  EXPECT_FALSE(ep.shutdown());
  EXPECT_NE(ep.loss_text().find("the firmware closed the connection"), std::string::npos)
      << ep.loss_text();
}

TEST(HilEndpointTcp, ResetConnectionIsALostLinkNotASignal) {
  // A TCP client that resets (SO_LINGER 0): the endpoint's next write gets ECONNRESET/EPIPE.
  std::atomic<std::uint16_t> port{0};
  std::atomic<bool> accepted{false};
  std::thread client([&] {
    while (port == 0) std::this_thread::yield();
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool connected = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    while (connected && !accepted) std::this_thread::yield();
    const linger l{1, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_LINGER, &l, sizeof l);
    ::close(fd);  // RST
  });
  SocketPort sp =
      SocketPort::accept_tcp("127.0.0.1", 0, 60'000, [&](std::uint16_t b) { port = b; });
  accepted = true;
  client.join();
  HilEndpoint ep(sp, quick());
  fc::VehicleState s{};
  for (int k = 0; k < 4 && !ep.link_lost(); ++k)
    ep.tick(static_cast<std::uint64_t>(k) * 4000, s, {});
  EXPECT_EQ(ep.loss(), sim::hil::LinkLoss::Closed) << ep.loss_text();
}

TEST_F(HilEndpointTest, StatustextFloodIsBoundedAndSpoofedFailuresRefused) {
  HilEndpointConfig cfg = quick();
  cfg.reply_timeout_ms =
      60'000;  // the flood takes a while to read on a loaded host; it ends with the reply
  cfg.first_reply_timeout_ms = 60'000;
  cfg.max_texts = 100;
  HilEndpoint ep(sim_, cfg);
  std::vector<std::uint8_t> received;
  ep.capture(nullptr, &received);
  constexpr int kFlood = 200'000;
  std::thread peer([&] {
    mav::FrameEncoder enc{{1, 1}};
    for (int i = 0; i < kFlood; ++i) {
      // Spoofed events: a time never sent, bad format, wrong severity, impossible states.
      static constexpr std::array<std::string_view, 6> kSpoofs{
          "FAIL t_ms=5 0->1 mask=0x01",  "FAIL t_ms=0 0->1 mask=0x01 extra",
          "FAIL t_ms=0 0->99 mask=0x01", "FAIL t_ms=00 0->1 mask=0x01",
          "FAIL t_ms=0 0->1 mask=0xff",  "FAILURE of everything"};
      put(fw_, text(kSpoofs[static_cast<std::size_t>(i) % kSpoofs.size()], enc));
    }
    put(fw_, text("FAIL t_ms=0 0->1 mask=0x01", enc, mav::MavSeverity::Info));  // wrong severity
    put(fw_, text("FAIL t_ms=0 0->1 mask=0x01", enc));                          // the real one
    put(fw_, text("FAIL t_ms=0 1->2 mask=0x03", enc));  // a second event at the same time
    mav::NamedValueFloat v;
    for (int i = 0; i < 1000; ++i) {
      const std::string name = "x" + std::to_string(i) + "_max";
      std::fill(v.name.begin(), v.name.end(), '\0');
      std::copy_n(name.begin(), std::min(name.size(), v.name.size()), v.name.begin());
      put(fw_, frame(v, enc));
    }
    put(fw_, reply(0, enc));
  });
  ep.tick(0, state_, rc_);
  peer.join();
  const auto& st = ep.stats();
  EXPECT_EQ(st.replies, 1U);
  EXPECT_EQ(st.statustexts, static_cast<std::uint64_t>(kFlood) + 3);
  EXPECT_EQ(ep.texts().size(), 100U);
  EXPECT_EQ(st.texts_dropped, static_cast<std::uint64_t>(kFlood) + 3 - 100);
  EXPECT_EQ(st.bad_failure_texts,
            static_cast<std::uint64_t>(kFlood) + 2);  // every spoof, and the last two
  ASSERT_EQ(ep.failures().size(), 1U);
  EXPECT_EQ(ep.failures()[0], (sim::hil::ReportedFailure{0, 0, 1, 1}));
  EXPECT_EQ(st.ignored_values, 1000U);
  EXPECT_TRUE(ep.perf().empty());
  EXPECT_EQ(received.size() + st.capture_dropped_bytes, ep.parser_stats().bytes);
}

TEST(HilEndpointCapture, IsBoundedAndCountsWhatItLeftOut) {
  auto [sim, fw] = SocketPort::pair();
  HilEndpointConfig cfg = quick();
  cfg.max_capture_bytes = 100;
  HilEndpoint ep(sim, cfg);
  std::vector<std::uint8_t> sent;
  ep.capture(&sent, nullptr);
  mav::FrameEncoder enc{{1, 1}};
  const std::vector<std::uint8_t> r = reply(0, enc);
  ASSERT_EQ(fw.write(r), r.size());
  ep.tick(0, fc::VehicleState{}, hal::RcFrame{});
  EXPECT_EQ(sent.size(), 100U);
  EXPECT_GT(ep.stats().capture_dropped_bytes, 0U);
}

TEST(FailureText, OnlyTheFirmwaresExactFormat) {
  using sim::hil::parse_failure_text;
  EXPECT_EQ(parse_failure_text("FAIL t_ms=20000 0->3 mask=0x05"),
            (sim::hil::ReportedFailure{20000, 0, 3, 5}));
  EXPECT_EQ(parse_failure_text("FAIL t_ms=0 31->0 mask=0x1f"),
            (sim::hil::ReportedFailure{0, 31, 0, 31}));
  for (const char* bad :
       {"FAIL t_ms=20000 0->3 mask=0x05 ", "FAIL t_ms=-1 0->3 mask=0x05",
        "FAIL t_ms=+1 0->3 mask=0x05", "FAIL t_ms=01 0->3 mask=0x05", "FAIL t_ms=1 32->3 mask=0x05",
        "FAIL t_ms=1 0->3 mask=0x20", "FAIL t_ms=1 0->3 mask=0x5", "FAIL t_ms=1 0->3 mask=0x0F",
        "FAIL t_ms=1 0-> 3 mask=0x05", "FAIL t_ms=1234567890123456 0->3 mask=0x05",
        "fail t_ms=1 0->3 mask=0x05", ""}) {
    EXPECT_FALSE(parse_failure_text(bad).has_value()) << bad;
  }
}

}  // namespace

namespace {

TEST(HilEndpointGcs, HeartbeatsOncePerSimulatedSecondUntilTheConfiguredTime) {
  auto [sim, fw] = SocketPort::pair();
  HilEndpointConfig cfg = quick();
  cfg.gcs_heartbeat_until_us = 2'500'000;
  HilEndpoint ep(sim, cfg);
  std::vector<std::uint8_t> sent;
  ep.capture(&sent, nullptr);
  mav::FrameEncoder enc{{1, 1}};
  // 100 ms steps (the firmware side is not read: the socket's buffer must not fill).
  for (std::uint64_t t = 0; t <= 4'000'000; t += 100'000) {
    const std::vector<std::uint8_t> r = reply(t, enc);
    ASSERT_EQ(fw.write(r), r.size());
    ep.tick(t, fc::VehicleState{}, hal::RcFrame{});
  }
  // At 0, 1 and 2 s (not at 3 s: past 2.5 s), from QGC's address, typed MAV_TYPE_GCS.
  EXPECT_EQ(ep.stats().gcs_heartbeats, 3U);
  mav::Parser p;
  std::vector<mav::Frame> hb;
  p.push(sent, [&](const mav::Frame& f) {
    if (f.msgid == mav::Heartbeat::kId) hb.push_back(f);
  });
  ASSERT_EQ(hb.size(), 3U);
  for (const mav::Frame& f : hb) {
    EXPECT_EQ(f.source.system_id, 255);
    EXPECT_EQ(f.source.component_id, 190);
    EXPECT_EQ(mav::decode<mav::Heartbeat>(f)->type, 6);
  }
}

TEST(HilEndpointGcs, NoHeartbeatByDefault) {
  auto [sim, fw] = SocketPort::pair();
  HilEndpoint ep(sim, quick());
  mav::FrameEncoder enc{{1, 1}};
  const std::vector<std::uint8_t> r = reply(0, enc);
  ASSERT_EQ(fw.write(r), r.size());
  ep.tick(0, fc::VehicleState{}, hal::RcFrame{});
  EXPECT_EQ(ep.stats().gcs_heartbeats, 0U);
}

/// The message ids the endpoint sent at each tick, each with its sample attached; `frames`: all
/// frames sent, when not null.
std::vector<std::vector<std::uint32_t>> steps_sent(sim::hil::HilInputMode mode,
                                                   std::vector<sim::SensorSample> samples,
                                                   std::vector<mav::Frame>* frames) {
  auto [sim, fw] = SocketPort::pair();
  HilEndpointConfig cfg = quick();
  cfg.input = mode;
  HilEndpoint ep(sim, cfg);
  std::vector<std::uint8_t> sent;
  ep.capture(&sent, nullptr);
  mav::FrameEncoder enc{{1, 1}};
  std::vector<std::vector<std::uint32_t>> steps;
  std::size_t seen = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::uint64_t t = samples[i].time_us;
    ep.attach_sensors(&samples[i]);
    const std::vector<std::uint8_t> r = reply(t, enc);
    EXPECT_EQ(fw.write(r), r.size());
    ep.tick(t, fc::VehicleState{}, hal::RcFrame{});
    std::vector<mav::Frame> now;
    mav::Parser p;
    p.push(std::span<const std::uint8_t>(sent), [&](const mav::Frame& f) { now.push_back(f); });
    std::vector<std::uint32_t> ids;
    for (std::size_t k = seen; k < now.size(); ++k) ids.push_back(now[k].msgid);
    seen = now.size();
    steps.push_back(ids);
    if (frames != nullptr && i + 1 == samples.size()) *frames = now;
  }
  return steps;
}

sim::SensorSample sample_at(std::uint64_t t_us, bool gps, bool baro, bool mag, bool pitot) {
  sim::SensorSample s;
  s.time_us = t_us;
  s.accel_frd = {0.1, 0.0, -9.8};
  s.mag_frd = {0.21, 0.01, 0.43};
  s.baro_pressure_pa = 101000.0;
  s.baro_temperature_c = 14.0;
  s.diff_pressure_pa = 120.0;
  s.gps_pos_ned = {3.0, -2.0, -1.0};
  s.gps_vel_ned = {14.0, 1.0, -0.5};
  s.gps_fresh = gps;
  s.baro_fresh = baro;
  s.mag_fresh = mag;
  s.airspeed_fresh = pitot;
  return s;
}

TEST(HilEndpointInput, SensorModeSendsThePx4SetWithTheSensorLastAndHonestBits) {
  std::vector<mav::Frame> frames;
  const auto steps =
      steps_sent(sim::hil::HilInputMode::Sensors,
                 {sample_at(0, true, true, true, true), sample_at(4000, false, false, false, false),
                  sample_at(8000, false, true, false, true)},
                 &frames);
  using Ids = std::vector<std::uint32_t>;
  EXPECT_EQ(steps[0], (Ids{mav::HilGps::kId, mav::RcChannels::kId, mav::HilSensor::kId}));
  EXPECT_EQ(steps[1], (Ids{mav::RcChannels::kId, mav::HilSensor::kId}));  // no new fix
  EXPECT_EQ(steps[2], (Ids{mav::RcChannels::kId, mav::HilSensor::kId}));
  std::vector<mav::HilSensor> sensors;
  for (const mav::Frame& f : frames) {
    if (const auto m = mav::decode<mav::HilSensor>(f)) sensors.push_back(*m);
    if (const auto g = mav::decode<mav::HilGps>(f)) {
      EXPECT_EQ(g->fix_type, 3);
      EXPECT_EQ(g->satellites_visible, 10);
      EXPECT_EQ(g->eph, 71);  // sqrt(2) * 0.5 m
      EXPECT_EQ(g->epv, 75);  // 1.5 * 0.5 m
      EXPECT_EQ(g->vn, 1400);
      EXPECT_EQ(g->vd, -50);
      EXPECT_TRUE(fw::hil_gps_usable(*g));  // the firmware fuses it
    }
  }
  ASSERT_EQ(sensors.size(), 3U);
  namespace field = fw::hil_field;
  EXPECT_EQ(sensors[0].fields_updated, mav::kHilSensorAllFields);
  EXPECT_EQ(sensors[1].fields_updated, field::kAccel | field::kGyro);
  EXPECT_EQ(sensors[2].fields_updated, field::kAccel | field::kGyro | field::kAbsPressure |
                                           field::kPressureAlt | field::kTemperature |
                                           field::kDiffPressure);
  EXPECT_FLOAT_EQ(sensors[2].abs_pressure, 1010.0F);
  EXPECT_FLOAT_EQ(sensors[2].diff_pressure, 1.2F);
  for (const mav::HilSensor& m : sensors) EXPECT_EQ(fw::check_hil_sensor(m), fw::HilReject::None);
}

TEST(HilEndpointInput, StateModeSendsOnlyTheStateAfterTheRc) {
  const auto steps = steps_sent(
      sim::hil::HilInputMode::State,
      {sample_at(0, true, true, true, true), sample_at(4000, false, false, false, false)}, nullptr);
  using Ids = std::vector<std::uint32_t>;
  for (const Ids& ids : steps) {
    EXPECT_EQ(ids, (Ids{mav::RcChannels::kId, mav::HilStateQuaternion::kId}));
  }
}

}  // namespace
