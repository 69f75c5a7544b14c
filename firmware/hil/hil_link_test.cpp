// SPDX-License-Identifier: MIT
#include "firmware/hil/hil_link.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "firmware/hil/hil_actuator_mapping.hpp"
#include "shared/mavlink/command_ack.hpp"
#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/heartbeat.hpp"
#include "shared/mavlink/hil_actuator_controls.hpp"
#include "shared/mavlink/hil_gps.hpp"
#include "shared/mavlink/hil_rc_inputs_raw.hpp"
#include "shared/mavlink/hil_sensor.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"
#include "shared/mavlink/mav_enums.hpp"
#include "shared/mavlink/named_value_float.hpp"
#include "shared/mavlink/rc_channels.hpp"
#include "shared/mavlink/statustext.hpp"

namespace {

namespace mav = fc::mavlink;

/// A serial port that keeps what is written and hands out what the test queued.
struct FakePort {
  std::vector<std::uint8_t> out;
  std::vector<std::uint8_t> in;
  std::size_t in_pos = 0;
  std::size_t write(std::span<const std::uint8_t> b) {
    out.insert(out.end(), b.begin(), b.end());
    return b.size();
  }
  std::size_t read(std::span<std::uint8_t> b) {
    std::size_t n = 0;
    while (n < b.size() && in_pos < in.size()) b[n++] = in[in_pos++];
    return n;
  }
  std::uint32_t dropped() const { return 0; }
};
static_assert(hal::SerialPort<FakePort>);

template <class M>
std::vector<std::uint8_t> frame(const M& m, mav::FrameEncoder& enc) {
  std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
  const std::size_t n = enc.encode(m, buf);
  return {buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n)};
}

std::vector<mav::Frame> parse(const std::vector<std::uint8_t>& bytes) {
  mav::Parser p;
  std::vector<mav::Frame> frames;
  p.push(std::span<const std::uint8_t>(bytes), [&](const mav::Frame& f) { frames.push_back(f); });
  return frames;
}

mav::HilStateQuaternion home_state() {
  mav::HilStateQuaternion m;
  m.time_usec = 4000;
  m.lat = 473977418;
  m.lon = 85455939;
  m.alt = 488000;
  return m;
}

class HilLinkTest : public ::testing::Test {
 protected:
  mav::FrameEncoder sim_{{0, 0}};
  fw::HilLink link_;
  bool feed(const std::vector<std::uint8_t>& b) { return link_.receive(b); }
};

TEST_F(HilLinkTest, FirstStateIsHomeAndUnitsConvert) {
  ASSERT_TRUE(feed(frame(home_state(), sim_)));
  EXPECT_EQ(link_.state().pos_ned, Eigen::Vector3f::Zero());
  EXPECT_TRUE(link_.state().landed);

  mav::HilStateQuaternion m = home_state();
  m.time_usec = 8000;
  m.lat += 1000;    // 1000 degE7 north: R * 1e-4 deg = 6371000 * 1.745329e-6 = 11.1195 m
  m.alt += 10'000;  // 10 m up
  // 30 deg yaw: q = (cos 15deg, 0, 0, sin 15deg)
  m.attitude_quaternion = {0.96592583F, 0.0F, 0.0F, 0.25881905F};
  m.rollspeed = 0.1F;
  m.vx = 1500;  // 15 m/s north
  m.vz = -120;  // climbing 1.2 m/s
  m.ind_airspeed = 1480;
  m.true_airspeed = 1510;
  m.xacc = 1000;  // 1 g forward = 9.80665 m/s^2
  m.zacc = -1000;
  ASSERT_TRUE(feed(frame(m, sim_)));
  const fc::VehicleState& s = link_.state();
  EXPECT_EQ(s.time_us, 8000U);
  EXPECT_NEAR(s.pos_ned.x(), 11.1195F, 1e-3F);
  EXPECT_NEAR(s.pos_ned.y(), 0.0F, 1e-6F);
  EXPECT_NEAR(s.pos_ned.z(), -10.0F, 1e-6F);
  EXPECT_NEAR(s.vel_ned.x(), 15.0F, 1e-5F);
  EXPECT_NEAR(s.vel_ned.z(), -1.2F, 1e-5F);
  EXPECT_NEAR(s.accel_b.x(), 9.80665F, 1e-4F);
  EXPECT_NEAR(s.accel_b.z(), -9.80665F, 1e-4F);
  EXPECT_NEAR(s.airspeed_ias, 14.8F, 1e-5F);
  EXPECT_NEAR(s.airspeed_tas, 15.1F, 1e-5F);
  EXPECT_FLOAT_EQ(s.rates_b.x(), 0.1F);
  EXPECT_NEAR(s.q_nb.w(), 0.96592583F, 1e-7F);
  EXPECT_NEAR(s.q_nb.z(), 0.25881905F, 1e-7F);
  EXPECT_FALSE(s.landed);
}

TEST_F(HilLinkTest, EastScalesWithCosineOfHomeLatitude) {
  ASSERT_TRUE(feed(frame(home_state(), sim_)));
  mav::HilStateQuaternion m = home_state();
  m.time_usec = 8000;
  m.lon += 1000;  // 11.1195 m * cos(47.3977418 deg) = 11.1195 * 0.676890 = 7.5266 m
  ASSERT_TRUE(feed(frame(m, sim_)));
  EXPECT_NEAR(link_.state().pos_ned.y(), 7.5266F, 2e-3F);
}

TEST_F(HilLinkTest, StaleAndBrokenStatesAreCountedNotUsed) {
  ASSERT_TRUE(feed(frame(home_state(), sim_)));
  mav::HilStateQuaternion m = home_state();
  m.lat += 5000;
  EXPECT_FALSE(feed(frame(m, sim_)));  // same time: stale
  EXPECT_EQ(link_.stats().stale, 1U);
  m.time_usec = 8000;
  m.attitude_quaternion = {0.5F, 0.0F, 0.0F, 0.0F};  // norm 0.25
  EXPECT_FALSE(feed(frame(m, sim_)));
  EXPECT_EQ(link_.last_reject(), fw::HilReject::BadQuaternion);
  m.attitude_quaternion = {NAN, 0.0F, 0.0F, 0.0F};
  EXPECT_FALSE(feed(frame(m, sim_)));
  EXPECT_EQ(link_.last_reject(), fw::HilReject::NonFinite);
  EXPECT_EQ(link_.stats().rejected, 2U);
  EXPECT_EQ(link_.stats().states, 1U);
  EXPECT_EQ(link_.state().pos_ned, Eigen::Vector3f::Zero());  // still the first
}

TEST_F(HilLinkTest, RcChannelsBecomeAnRcFrame) {
  mav::RcChannels rc;
  rc.time_boot_ms = 12;
  rc.chancount = 8;
  rc.chan_raw.fill(0xFFFF);
  for (std::size_t i = 0; i < 8; ++i) rc.chan_raw[i] = 1500;
  rc.chan_raw[7] = 2000;
  feed(frame(rc, sim_));
  EXPECT_EQ(link_.rc().channel_count, 8);
  EXPECT_EQ(link_.rc().pulse_us[7], 2000);
  EXPECT_EQ(link_.rc().pulse_us[8], 0);
  EXPECT_EQ(link_.rc().time_us, 12000U);
  rc.chancount = 19;
  feed(frame(rc, sim_));
  EXPECT_EQ(link_.stats().rejected, 1U);
  EXPECT_EQ(link_.stats().rc_frames, 1U);
}

TEST_F(HilLinkTest, HilRcInputsRawCountsUpToTheLastChannelInUse) {
  mav::HilRcInputsRaw rc;
  rc.time_usec = 5000;
  rc.chan_raw = {1500, 1500, 1000, 1500, 0, 0, 0, 2000, 0, 0, 0, 0};
  feed(frame(rc, sim_));
  EXPECT_EQ(link_.rc().channel_count, 8);  // channel 8 is the last non-zero one
  EXPECT_EQ(link_.rc().pulse_us[7], 2000);
  EXPECT_EQ(link_.rc().pulse_us[4], 0);
  EXPECT_EQ(link_.rc().time_us, 5000U);
}

TEST_F(HilLinkTest, GpsIsKeptAndOutOfRangeFixRejected) {
  mav::HilGps g;
  g.lat = 473977418;
  g.lon = 85455939;
  g.fix_type = 3;
  feed(frame(g, sim_));
  EXPECT_EQ(link_.stats().gps, 1U);
  EXPECT_EQ(link_.gps().lat, 473977418);
  g.lat = 950'000'000;  // 95 degrees
  feed(frame(g, sim_));
  EXPECT_EQ(link_.stats().gps, 1U);
  EXPECT_EQ(link_.last_reject(), fw::HilReject::OutOfRange);
}

TEST_F(HilLinkTest, ActuatorControlsUseTheDocumentedOrderAndRanges) {
  FakePort port;
  fc::ActuatorCommands c;
  c.value = {0.25F, -0.5F, 2.0F, 0.75F, -0.125F};  // ELE out of range: clamped to 1
  link_.send_actuators(port, 123456, c, true);
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), 1U);
  const auto m = mav::decode<mav::HilActuatorControls>(frames[0]);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->time_usec, 123456U);
  EXPECT_EQ(m->mode, 128);
  EXPECT_EQ(m->flags, 1U);
  EXPECT_EQ(m->controls[0], 0.25F);
  EXPECT_EQ(m->controls[1], -0.5F);
  EXPECT_EQ(m->controls[2], 1.0F);
  EXPECT_EQ(m->controls[3], 0.75F);  // throttle at index 3 (PX4 HITL)
  EXPECT_EQ(m->controls[4], -0.125F);
  EXPECT_EQ(m->controls[5], 0.0F);

  fc::ActuatorCommands back;
  EXPECT_TRUE(fw::from_hil_controls(m->controls, back));
  EXPECT_EQ(back.value[3], 0.75F);
  auto bad = m->controls;
  bad[3] = -0.5F;  // negative throttle
  EXPECT_FALSE(fw::from_hil_controls(bad, back));
}

TEST_F(HilLinkTest, HeartbeatOncePerSecond) {
  FakePort port;
  link_.send_heartbeat_if_due(port, 0, false);
  link_.send_heartbeat_if_due(port, 999'999, false);
  link_.send_heartbeat_if_due(port, 1'000'000, true);
  link_.send_heartbeat_if_due(port, 1'500'000, true);  // not yet: next at 2 s
  link_.send_heartbeat_if_due(port, 10'000, true);  // 1.99 s early: still the same clock, not yet
  link_.send_heartbeat_if_due(port, 60'000'000, true);  // sent; next at 61 s
  link_.send_heartbeat_if_due(port, 200'000,
                              false);  // 60.8 s early: the clock base changed, at once
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), 4U);
  EXPECT_EQ(mav::decode<mav::Heartbeat>(frames[0])->type, 1);  // MAV_TYPE_FIXED_WING
  // PX4 v1.10 in an auto mode: CUSTOM_MODE_ENABLED, AUTO | GUIDED | STABILIZE, HIL, armed;
  // autopilot MAV_AUTOPILOT_PX4 and custom mode AUTO/MISSION (QGC picks its PX4 plugin by these).
  EXPECT_EQ(mav::decode<mav::Heartbeat>(frames[1])->base_mode, 128 | 32 | 16 | 8 | 4 | 1);
  EXPECT_EQ(mav::decode<mav::Heartbeat>(frames[1])->autopilot, 12);
  EXPECT_EQ(mav::decode<mav::Heartbeat>(frames[1])->custom_mode, 0x04040000U);
}

TEST_F(HilLinkTest, ShutdownCommandIsAcknowledged) {
  mav::CommandLong cmd;
  cmd.command = 246;
  cmd.param[0] = 2.0F;
  cmd.target_system = 1;
  feed(frame(cmd, sim_));
  EXPECT_TRUE(link_.shutdown_requested());
  cmd.command = 511;
  feed(frame(cmd, sim_));
  cmd.target_system = 7;  // someone else's
  feed(frame(cmd, sim_));
  FakePort port;
  link_.send_pending_acks(port);
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_EQ(mav::decode<mav::CommandAck>(frames[0])->result, 0);  // accepted
  EXPECT_EQ(mav::decode<mav::CommandAck>(frames[1])->command, 511);
  EXPECT_EQ(mav::decode<mav::CommandAck>(frames[1])->result, 3);  // unsupported
  EXPECT_EQ(link_.stats().ignored, 1U);
}

TEST_F(HilLinkTest, AcksAreAddressedToTheRequesterAndAFullQueueIsCounted) {
  mav::FrameEncoder qgc{{255, 190}};
  mav::CommandLong cmd;
  cmd.command = 511;  // unsupported here: acked all the same
  cmd.target_system = 1;
  for (std::size_t i = 0; i < fw::HilLink::kAckQueue + 2; ++i) feed(frame(cmd, qgc));
  EXPECT_EQ(link_.stats().acks_dropped, 2U);
  FakePort port;
  link_.send_pending_acks(port);
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), fw::HilLink::kAckQueue);
  for (const mav::Frame& f : frames) {
    const mav::CommandAck a = *mav::decode<mav::CommandAck>(f);
    EXPECT_EQ(a.command, 511);
    EXPECT_EQ(a.target_system, 255);
    EXPECT_EQ(a.target_component, 190);
  }
}

TEST_F(HilLinkTest, HeartbeatSystemStatusIsTheArmingStateAsPx4V110) {
  // get_mavlink_mode_state: ACTIVE when armed, STANDBY when not; a failsafe (here a lockdown,
  // armed with its outputs at their disarmed values) changes neither.
  EXPECT_TRUE(fw::HilLink::reports_armed(true, fc::NavState::Lockdown));
  EXPECT_TRUE(fw::HilLink::reports_armed(true, fc::NavState::Termination));
  EXPECT_FALSE(fw::HilLink::reports_armed(true, fc::NavState::NoState));
  EXPECT_FALSE(fw::HilLink::reports_armed(false, fc::NavState::Mission));
  FakePort port;
  link_.send_heartbeat_if_due(port, 0, fw::HilLink::reports_armed(true, fc::NavState::Lockdown),
                              fc::NavState::Lockdown);
  link_.send_heartbeat_if_due(port, 1'000'000, false, fc::NavState::Mission);
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), 2U);
  const mav::Heartbeat lockdown = *mav::decode<mav::Heartbeat>(frames[0]);
  EXPECT_EQ(lockdown.base_mode & 128, 128);  // MAV_MODE_FLAG_SAFETY_ARMED
  EXPECT_EQ(lockdown.system_status, 4);      // MAV_STATE_ACTIVE
  const mav::Heartbeat standby = *mav::decode<mav::Heartbeat>(frames[1]);
  EXPECT_EQ(standby.base_mode & 128, 0);
  EXPECT_EQ(standby.system_status, 3);  // MAV_STATE_STANDBY
}

TEST_F(HilLinkTest, FailureEventTextAndStatusOnChange) {
  FakePort port;
  fc::FailureEvent e;
  e.transition.time_us = 61'004'000;
  e.transition.from = 0;
  e.transition.to = 12;
  e.transition.mask = 0x05;
  link_.send_failure_event(port, e);
  link_.send_status_if_changed(port, 1000, 2, false, 12, 0x05);
  link_.send_status_if_changed(port, 2000, 2, false, 12, 0x05);  // unchanged: nothing
  link_.send_status_if_changed(port, 3000, 3, false, 12, 0x05);  // only MIS_IDX
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), 6U);
  const auto text = mav::decode<mav::Statustext>(frames[0]);
  EXPECT_EQ(std::string(text->text.data()), "FAIL t_ms=61004 0->12 mask=0x05");
  const auto mask = mav::decode<mav::NamedValueFloat>(frames[4]);
  EXPECT_EQ(std::string(mask->name.data(), 9), "FAIL_MASK");
  EXPECT_EQ(mask->value, 5.0F);
  const auto idx = mav::decode<mav::NamedValueFloat>(frames[5]);
  EXPECT_EQ(idx->value, 3.0F);
  EXPECT_EQ(idx->time_boot_ms, 3U);
}

TEST_F(HilLinkTest, FailsafeTextsCarryTimesStatesAndSeverity) {
  FakePort port;
  fc::FailsafeEvent e;
  e.time_us = 12'504'000;
  e.from = fc::NavState::Stabilized;
  e.to = fc::NavState::Return;
  e.causes_after = fc::failsafe_cause::kRcLoss;
  link_.send_failsafe_event(port, e);
  e.causes_before = e.causes_after;
  e.causes_after = 0;
  e.from = e.to;
  link_.send_failsafe_event(port, e);
  link_.send_state_loss(port, fc::LossChange::Lost, 7'250'000);
  link_.send_state_loss(port, fc::LossChange::Regained, 9'000'000);
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), 4U);
  const std::array<std::pair<const char*, std::uint8_t>, 4> want{{
      {"FS t_ms=12504 stabilized->return lost=0x01", 2},
      {"FS t_ms=12504 return->return lost=0x00", 6},
      {"FS board_ms=7250 HIL state lost, outputs safe", 2},
      {"FS board_ms=9000 HIL state back", 6},
  }};
  for (std::size_t i = 0; i < want.size(); ++i) {
    const auto t = mav::decode<mav::Statustext>(frames[i]);
    ASSERT_TRUE(t.has_value());
    EXPECT_EQ(std::string(t->text.data(), strnlen(t->text.data(), t->text.size())), want[i].first);
    EXPECT_EQ(t->severity, want[i].second);
  }
}

TEST_F(HilLinkTest, GcsHeartbeatsAreCountedOthersIgnored) {
  mav::Heartbeat gcs;
  gcs.type = static_cast<std::uint8_t>(mav::MavType::Gcs);
  mav::Heartbeat plane;
  plane.type = static_cast<std::uint8_t>(mav::MavType::FixedWing);
  feed(frame(gcs, sim_));
  feed(frame(plane, sim_));
  feed(frame(gcs, sim_));
  EXPECT_EQ(link_.stats().gcs_heartbeats, 2U);
  EXPECT_EQ(link_.stats().ignored, 1U);
}

mav::HilSensor sensor_at(std::uint64_t t_us) {
  mav::HilSensor m;
  m.time_usec = t_us;
  m.zacc = -9.80665F;
  m.xmag = 0.21F;
  m.zmag = 0.43F;
  m.abs_pressure = 955.0F;
  m.temperature = 12.0F;
  m.fields_updated = mav::kHilSensorAllFields;
  return m;
}

mav::HilGps fix_at(std::uint64_t t_us) {
  mav::HilGps g;
  g.time_usec = t_us;
  g.lat = 473977418;
  g.lon = 85455939;
  g.alt = 488000;
  g.eph = 71;
  g.epv = 75;
  g.fix_type = 3;
  g.satellites_visible = 10;
  return g;
}

TEST_F(HilLinkTest, SensorModeEachHilSensorIsAStepAndANewFixIsFreshOnce) {
  EXPECT_EQ(link_.input(), fw::HilInput::Undecided);
  EXPECT_FALSE(feed(frame(fix_at(4000), sim_)));  // a fix alone is no step; it is home
  EXPECT_TRUE(link_.projection().has_origin());
  ASSERT_TRUE(feed(frame(sensor_at(4000), sim_)));
  EXPECT_EQ(link_.input(), fw::HilInput::Sensors);
  EXPECT_EQ(link_.step_time_us(), 4000U);
  EXPECT_TRUE(link_.take_sensor_input().gps_fresh);
  EXPECT_EQ(link_.take_sensor_input().gps.pos_ned_m, Eigen::Vector3f::Zero());
  EXPECT_FLOAT_EQ(link_.take_sensor_input().imu.dt_s, 0.004F);  // the first: one base tick
  EXPECT_TRUE(link_.take_sensor_input().landed);
  ASSERT_TRUE(feed(frame(sensor_at(8000), sim_)));
  EXPECT_FALSE(link_.take_sensor_input().gps_fresh);  // no new fix this step
  EXPECT_FLOAT_EQ(link_.take_sensor_input().imu.dt_s, 0.004F);
  // A gap is integrated as at most kMaxImuDtUs.
  ASSERT_TRUE(feed(frame(sensor_at(1'008'000), sim_)));
  EXPECT_FLOAT_EQ(link_.take_sensor_input().imu.dt_s,
                  static_cast<float>(fw::HilLink::kMaxImuDtUs) * 1e-6F);
  // A state is then kept out of the flight: counted, not a step.
  mav::HilStateQuaternion st = home_state();
  st.time_usec = 1'012'000;
  EXPECT_FALSE(feed(frame(st, sim_)));
  EXPECT_EQ(link_.stats().states, 1U);
  EXPECT_EQ(link_.stats().sensors, 3U);
  EXPECT_EQ(link_.stats().steps, 3U);
  // The estimate stands for the state in the telemetry, at the step's time.
  fc::VehicleState est;
  est.time_us = 0;
  est.pos_ned = {10.0F, 0.0F, -30.0F};
  link_.set_estimate(1'008'000, est);
  EXPECT_EQ(link_.state().time_us, 1'008'000U);
  EXPECT_EQ(link_.fix().alt_mm, 518000);
  EXPECT_GT(link_.fix().lat_e7, 473977418);
}

TEST_F(HilLinkTest, SensorModeRejectsBrokenAndStaleSensorsAndKeepsPoorFixesOutOfTheEstimator) {
  ASSERT_TRUE(feed(frame(sensor_at(4000), sim_)));
  EXPECT_FALSE(link_.projection().has_origin());
  mav::HilGps poor = fix_at(8000);
  poor.satellites_visible = 4;
  EXPECT_FALSE(feed(frame(poor, sim_)));
  EXPECT_EQ(link_.stats().gps, 1U);
  EXPECT_EQ(link_.stats().gps_unusable, 1U);
  EXPECT_FALSE(link_.projection().has_origin());  // no home from a poor fix
  ASSERT_TRUE(feed(frame(sensor_at(8000), sim_)));
  EXPECT_FALSE(link_.take_sensor_input().gps_fresh);
  EXPECT_FALSE(feed(frame(sensor_at(8000), sim_)));  // same time: stale
  EXPECT_EQ(link_.last_reject(), fw::HilReject::Stale);
  mav::HilSensor bad = sensor_at(12000);
  bad.xgyro = NAN;
  EXPECT_FALSE(feed(frame(bad, sim_)));
  EXPECT_EQ(link_.last_reject(), fw::HilReject::NonFinite);
  bad = sensor_at(12000);
  bad.fields_updated = fw::hil_field::kMag;
  EXPECT_FALSE(feed(frame(bad, sim_)));
  EXPECT_EQ(link_.last_reject(), fw::HilReject::NoImu);
  bad = sensor_at(12000);
  bad.abs_pressure = 2000.0F;
  EXPECT_FALSE(feed(frame(bad, sim_)));
  EXPECT_EQ(link_.last_reject(), fw::HilReject::OutOfRange);
  EXPECT_EQ(link_.stats().rejected, 3U);
  EXPECT_EQ(link_.stats().stale, 1U);
  EXPECT_EQ(link_.stats().steps, 2U);
}

TEST_F(HilLinkTest, SensorModeConvertsWhenTakenWithTheStepsOwnFixAndEveryStepDetected) {
  // Step 1: home, flying fast (the land detector says airborne at once). Step 2 at rest, with a
  // fix 1000 degE7 north that arrives before step 1 is taken.
  mav::HilSensor fast = sensor_at(4000);
  fast.diff_pressure = 3.0F;  // 22 m/s indicated
  mav::HilGps moved = fix_at(8000);
  moved.lat += 1000;
  ASSERT_FALSE(feed(frame(fix_at(4000), sim_)));
  ASSERT_TRUE(feed(frame(fast, sim_)));
  ASSERT_FALSE(feed(frame(moved, sim_)));
  const fw::SensorInput first = link_.take_sensor_input();
  EXPECT_TRUE(first.gps_fresh);
  EXPECT_EQ(first.gps.pos_ned_m, Eigen::Vector3f::Zero());  // the step's fix, not the later one
  EXPECT_GT(first.airspeed_ias_m_s, 20.0F);
  EXPECT_FALSE(first.landed);
  ASSERT_TRUE(feed(frame(sensor_at(8000), sim_)));
  const fw::SensorInput second = link_.take_sensor_input();
  EXPECT_TRUE(second.gps_fresh);
  EXPECT_GT(second.gps.pos_ned_m.x(), 10.0F);
  EXPECT_FALSE(second.landed);                              // at rest for less than LNDFW_TRIG_TIME
  EXPECT_EQ(link_.take_sensor_input().imu.time_us, 8000U);  // a second take: the same step

  // The same frames in one read: step 1, never taken, is converted when step 2 arrives, so the
  // land detector has seen it and step 2 gets the same input.
  fw::HilLink all;
  std::vector<std::uint8_t> bytes;
  for (const auto& f : {frame(fix_at(4000), sim_), frame(fast, sim_), frame(moved, sim_),
                        frame(sensor_at(8000), sim_)}) {
    bytes.insert(bytes.end(), f.begin(), f.end());
  }
  ASSERT_TRUE(all.receive(bytes));
  EXPECT_EQ(all.stats().steps, 2U);
  const fw::SensorInput& both = all.take_sensor_input();
  EXPECT_EQ(both.imu.time_us, second.imu.time_us);
  EXPECT_EQ(both.imu.dt_s, second.imu.dt_s);
  EXPECT_EQ(both.gps.pos_ned_m, second.gps.pos_ned_m);
  EXPECT_EQ(both.baro.alt_m, second.baro.alt_m);
  EXPECT_EQ(both.airspeed.tas_m_s, second.airspeed.tas_m_s);
  EXPECT_EQ(both.landed, second.landed);
}

TEST_F(HilLinkTest, StateModeWhenTheStateComesFirstSensorsAreKeptNotFlown) {
  ASSERT_TRUE(feed(frame(home_state(), sim_)));
  EXPECT_EQ(link_.input(), fw::HilInput::State);
  EXPECT_FALSE(feed(frame(sensor_at(8000), sim_)));
  EXPECT_EQ(link_.stats().sensors, 1U);
  EXPECT_EQ(link_.sensor().time_usec, 8000U);
  EXPECT_EQ(link_.stats().steps, 1U);
}

TEST_F(HilLinkTest, PollTicksEachStateOnce) {
  FakePort port;
  mav::HilStateQuaternion a = home_state();
  mav::HilStateQuaternion b = home_state();
  b.time_usec = 8000;
  const auto fa = frame(a, sim_);
  const auto fb = frame(b, sim_);
  port.in.insert(port.in.end(), fa.begin(), fa.end());
  port.in.insert(port.in.end(), fb.begin(), fb.end());
  EXPECT_TRUE(link_.poll(port));
  EXPECT_EQ(link_.state().time_us, 4000U);
  EXPECT_TRUE(link_.poll(port));
  EXPECT_EQ(link_.state().time_us, 8000U);
  EXPECT_FALSE(link_.poll(port));
}

TEST_F(HilLinkTest, PollStopsAtACommandSoItsAckIsNotHeldBack) {
  // The simulator sends the shutdown command and then only waits for the ack: a poll that read
  // on would wait for bytes that never come (a waiting port) or keep the ack to the period's end.
  FakePort port;
  mav::CommandLong cmd;
  cmd.command = 246;
  cmd.param[0] = 2.0F;
  cmd.target_system = 1;
  const auto fc = frame(cmd, sim_);
  const auto fs = frame(home_state(), sim_);
  port.in.insert(port.in.end(), fc.begin(), fc.end());
  port.in.insert(port.in.end(), fs.begin(), fs.end());
  EXPECT_FALSE(link_.poll(port));
  EXPECT_TRUE(link_.shutdown_requested());
  EXPECT_EQ(port.in_pos, fc.size());  // nothing read past the command
  EXPECT_FALSE(link_.poll(port));     // the ack is still owed: no more reading
  EXPECT_EQ(port.in_pos, fc.size());
  link_.send_pending_acks(port);
  ASSERT_EQ(parse(port.out).size(), 1U);
  EXPECT_TRUE(link_.poll(port));  // acked: the state behind it is read
}

TEST_F(HilLinkTest, PerfValuesAreWorstAndMeanPerTaskInBudgetOrder) {
  struct Source {
    std::array<fw::PerfCounter, fw::kTaskCount> c{};
    const fw::PerfCounter& perf(fw::Task t) const { return c[static_cast<std::size_t>(t)]; }
  } source;
  source.c[static_cast<std::size_t>(fw::Task::Tick)].add(4000);
  source.c[static_cast<std::size_t>(fw::Task::Tick)].add(6200);
  source.c[static_cast<std::size_t>(fw::Task::MavlinkParse)].add(90);
  FakePort port;
  link_.send_perf(port, source, 20'000'123);
  const auto frames = parse(port.out);
  ASSERT_EQ(frames.size(), 2 * fw::kTaskCount);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto v = mav::decode<mav::NamedValueFloat>(frames[i]);
    ASSERT_TRUE(v.has_value()) << i;
    const std::string name(v->name.data(), std::find(v->name.begin(), v->name.end(), '\0'));
    const std::string want =
        std::string(fw::kTaskBudgets[i / 2].short_name) + (i % 2 == 0 ? "_max" : "_avg");
    EXPECT_EQ(name, want);
    EXPECT_EQ(v->time_boot_ms, 20'000U);
    EXPECT_EQ(frames[i].source.system_id, 1);
  }
  EXPECT_EQ(mav::decode<mav::NamedValueFloat>(frames[0])->value, 6200.0F);  // tick_max
  EXPECT_EQ(mav::decode<mav::NamedValueFloat>(frames[1])->value, 5100.0F);  // tick_avg
  const std::size_t mav_at = 2 * static_cast<std::size_t>(fw::Task::MavlinkParse);
  EXPECT_EQ(mav::decode<mav::NamedValueFloat>(frames[mav_at])->value, 90.0F);
  EXPECT_EQ(mav::decode<mav::NamedValueFloat>(frames[2])->value, 0.0F);  // a task not run yet
  EXPECT_EQ(link_.stats().tx_dropped_bytes, 0U);
}

TEST(LocalProjection, RoundTripWithinTheWireQuantum) {
  fw::LocalProjection p;
  p.set_origin({473977418, 85455939, 488000});
  const Eigen::Vector3d ned(812.34, -377.21, -41.5);
  const Eigen::Vector3f back = p.to_ned(p.to_fix(ned));
  EXPECT_NEAR(back.x(), 812.34F, 0.006F);  // half a degE7 of latitude = 0.56 cm
  EXPECT_NEAR(back.y(), -377.21F, 0.006F);
  EXPECT_NEAR(back.z(), -41.5F, 0.0005F);
}

}  // namespace
