// SPDX-License-Identifier: MIT
#include "sim/hil/hil_endpoint.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "firmware/hil/hil_actuator_mapping.hpp"
#include "shared/mavlink/command_ack.hpp"
#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/heartbeat.hpp"
#include "shared/mavlink/hil_actuator_controls.hpp"
#include "shared/mavlink/hil_gps.hpp"
#include "shared/mavlink/hil_sensor.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"
#include "shared/mavlink/mav_enums.hpp"
#include "shared/mavlink/named_value_float.hpp"
#include "shared/mavlink/rc_channels.hpp"
#include "shared/mavlink/statustext.hpp"

namespace sim::hil {
namespace {

namespace mav = fc::mavlink;
constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;

template <class T>
T saturate(double v) {
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::lround(std::clamp(std::isfinite(v) ? v : 0.0, lo, hi)));
}

/// ISA static pressure at `alt_m` MSL, Pa (only when no sensor sample is attached).
double isa_pressure_pa(double alt_m) { return 101325.0 * std::pow(1.0 - 2.25577e-5 * alt_m, 5.25588); }

std::string name_of(const mav::NamedValueFloat& m) {
  return std::string(m.name.data(), std::find(m.name.begin(), m.name.end(), '\0'));
}

/// The firmware's perf counters: `<task>_max` / `<task>_avg` (fw::HilLink::send_perf).
bool is_perf_name(const std::string& name) {
  return name.size() > 4 && (name.ends_with("_max") || name.ends_with("_avg"));
}

}  // namespace

HilEndpoint::HilEndpoint(SocketPort& port, const HilEndpointConfig& config) : port_(port), cfg_(config) {
  projection_.set_origin(cfg_.home);
}

template <class M>
void HilEndpoint::send(const M& m) {
  std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
  const std::size_t n = encoder_.encode(m, buf);
  const std::span<const std::uint8_t> frame(buf.data(), n);
  port_.write(frame);
  if (sent_capture_ != nullptr) sent_capture_->insert(sent_capture_->end(), frame.begin(), frame.end());
}

fc::ActuatorCommands HilEndpoint::tick(std::uint64_t now_us, const fc::VehicleState& state, const hal::RcFrame& rc) {
  const Eigen::Vector3d pos = state.pos_ned.cast<double>();
  const Eigen::Vector3d vel = state.vel_ned.cast<double>();
  const double alt_msl = static_cast<double>(cfg_.home.alt_mm) * 1e-3 - pos.z();

  mav::HilSensor sensor;
  sensor.time_usec = now_us;
  sensor.fields_updated = mav::kHilSensorAllFields;  // every step, as PX4's Gazebo plugin does
  if (sensors_ != nullptr) {
    const SensorSample& s = *sensors_;
    sensor.xacc = static_cast<float>(s.accel_frd.x());
    sensor.yacc = static_cast<float>(s.accel_frd.y());
    sensor.zacc = static_cast<float>(s.accel_frd.z());
    sensor.xgyro = static_cast<float>(s.gyro_frd.x());
    sensor.ygyro = static_cast<float>(s.gyro_frd.y());
    sensor.zgyro = static_cast<float>(s.gyro_frd.z());
    sensor.xmag = static_cast<float>(s.mag_frd.x());
    sensor.ymag = static_cast<float>(s.mag_frd.y());
    sensor.zmag = static_cast<float>(s.mag_frd.z());
    sensor.abs_pressure = static_cast<float>(s.baro_pressure_pa * 0.01);
    sensor.diff_pressure = static_cast<float>(s.diff_pressure_pa * 0.01);
    sensor.pressure_alt = static_cast<float>(s.baro_alt_m);
    sensor.temperature = static_cast<float>(s.baro_temperature_c);
  } else {
    sensor.xacc = state.accel_b.x();
    sensor.yacc = state.accel_b.y();
    sensor.zacc = state.accel_b.z();
    sensor.xgyro = state.rates_b.x();
    sensor.ygyro = state.rates_b.y();
    sensor.zgyro = state.rates_b.z();
    sensor.abs_pressure = static_cast<float>(isa_pressure_pa(alt_msl) * 0.01);
    // q = rho/2 V^2 with sea-level density: 0.5 * 1.225 * V^2 Pa
    const double ias = static_cast<double>(state.airspeed_ias);
    sensor.diff_pressure = static_cast<float>(0.5 * 1.225 * ias * ias * 0.01);
    sensor.pressure_alt = static_cast<float>(alt_msl);
    sensor.temperature = static_cast<float>(15.0 - 0.0065 * alt_msl);
  }
  send(sensor);

  if (now_us >= next_gps_us_) {
    next_gps_us_ = now_us + cfg_.gps_period_us;
    const Eigen::Vector3d gpos = sensors_ != nullptr ? sensors_->gps_pos_ned : pos;
    const Eigen::Vector3d gvel = sensors_ != nullptr ? sensors_->gps_vel_ned : vel;
    const fw::LocalProjection::Fix fix = projection_.to_fix(gpos);
    mav::HilGps gps;
    gps.time_usec = now_us;
    gps.lat = fix.lat_e7;
    gps.lon = fix.lon_e7;
    gps.alt = fix.alt_mm;
    gps.eph = 30;
    gps.epv = 40;
    const double ground_speed = gvel.head<2>().norm();
    gps.vel = saturate<std::uint16_t>(ground_speed * 100.0);
    gps.vn = saturate<std::int16_t>(gvel.x() * 100.0);
    gps.ve = saturate<std::int16_t>(gvel.y() * 100.0);
    gps.vd = saturate<std::int16_t>(gvel.z() * 100.0);
    double cog_deg = std::atan2(gvel.y(), gvel.x()) * 180.0 / kPi;
    if (cog_deg < 0.0) cog_deg += 360.0;
    gps.cog = ground_speed > 0.5 ? saturate<std::uint16_t>(std::fmod(cog_deg, 360.0) * 100.0) : 0xFFFF;
    gps.fix_type = 3;
    gps.satellites_visible = 10;
    send(gps);
  }

  mav::RcChannels rcm;
  rcm.time_boot_ms = static_cast<std::uint32_t>(now_us / 1000U);
  rcm.chan_raw.fill(0xFFFF);  // UINT16_MAX: channel not present
  rcm.chancount = static_cast<std::uint8_t>(std::min<std::size_t>(rc.channel_count, mav::RcChannels::kChannels));
  for (std::size_t i = 0; i < rcm.chancount; ++i) rcm.chan_raw[i] = rc.pulse_us[i];
  send(rcm);

  // The state closes the step: the firmware ticks on it.
  const fw::LocalProjection::Fix fix = projection_.to_fix(pos);
  mav::HilStateQuaternion sq;
  sq.time_usec = now_us;
  sq.attitude_quaternion = {state.q_nb.w(), state.q_nb.x(), state.q_nb.y(), state.q_nb.z()};
  sq.rollspeed = state.rates_b.x();
  sq.pitchspeed = state.rates_b.y();
  sq.yawspeed = state.rates_b.z();
  sq.lat = fix.lat_e7;
  sq.lon = fix.lon_e7;
  sq.alt = fix.alt_mm;
  sq.vx = saturate<std::int16_t>(vel.x() * 100.0);
  sq.vy = saturate<std::int16_t>(vel.y() * 100.0);
  sq.vz = saturate<std::int16_t>(vel.z() * 100.0);
  sq.ind_airspeed = saturate<std::uint16_t>(static_cast<double>(state.airspeed_ias) * 100.0);
  sq.true_airspeed = saturate<std::uint16_t>(static_cast<double>(state.airspeed_tas) * 100.0);
  const Eigen::Vector3d acc_mg = state.accel_b.cast<double>() / kG * 1000.0;
  sq.xacc = saturate<std::int16_t>(acc_mg.x());
  sq.yacc = saturate<std::int16_t>(acc_mg.y());
  sq.zacc = saturate<std::int16_t>(acc_mg.z());
  send(sq);
  ++stats_.steps;

  bool got = false;
  const int timeout = stats_.replies == 0 ? cfg_.first_reply_timeout_ms : cfg_.reply_timeout_ms;
  if (pump(timeout, now_us, got)) {
    consecutive_timeouts_ = 0;
  } else {
    ++stats_.timeouts;
    ++consecutive_timeouts_;  // hold the last commands, as a servo would
  }
  return commands_;
}

bool HilEndpoint::pump(int timeout_ms, std::uint64_t now_us, bool& got_reply) {
  using Clock = std::chrono::steady_clock;  // only bounds the wait; never enters the simulation
  const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::array<std::uint8_t, 512> buf{};
  while (!got_reply && !port_.closed()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
    if (left <= 0 || !port_.wait_readable(static_cast<int>(left))) {
      if (Clock::now() >= end) break;
    }
    const std::size_t n = port_.read(buf);
    const std::span<const std::uint8_t> bytes(buf.data(), n);
    if (received_capture_ != nullptr) received_capture_->insert(received_capture_->end(), bytes.begin(), bytes.end());
    parser_.push(bytes, [&](const mav::Frame& f) { handle(f, now_us, got_reply); });
  }
  return got_reply;
}

void HilEndpoint::handle(const mav::Frame& f, std::uint64_t now_us, bool& got_reply) {
  if (const auto a = mav::decode<mav::HilActuatorControls>(f)) {
    if (a->time_usec != now_us) {
      ++stats_.stale_replies;
      return;
    }
    fc::ActuatorCommands c;
    if (!fw::from_hil_controls(a->controls, c)) {
      ++stats_.rejected_replies;
      got_reply = true;  // answered, but unusable: hold the last commands
      return;
    }
    commands_ = c;
    ++stats_.replies;
    got_reply = true;
  } else if (const auto v = mav::decode<mav::NamedValueFloat>(f)) {
    const std::string name = name_of(*v);
    const auto as_uint = [](float x) { return std::isfinite(x) && x >= 0.0F ? static_cast<unsigned>(x) : 0U; };
    if (name == "MIS_IDX") status_.mission_index = as_uint(v->value);
    if (name == "MIS_DONE") status_.mission_finished = v->value != 0.0F;
    if (name == "FAIL_MASK") status_.failure_mask = static_cast<std::uint8_t>(as_uint(v->value));
    if (is_perf_name(name)) {
      ++stats_.perf_values;
      perf_[name] = v->value;
    }
  } else if (const auto t = mav::decode<mav::Statustext>(f)) {
    ++stats_.statustexts;
    const std::string text(t->text.data(), std::find(t->text.begin(), t->text.end(), '\0'));
    texts_.push_back(text);
    unsigned long long ms = 0;
    ReportedFailure r;
    if (std::sscanf(text.c_str(), "FAIL t_ms=%llu %u->%u mask=0x%x", &ms, &r.from, &r.to, &r.mask) == 4) {
      r.time_ms = ms;
      failures_.push_back(r);
    }
  } else if (mav::decode<mav::Heartbeat>(f)) {
    ++stats_.heartbeats;
  } else if (const auto k = mav::decode<mav::CommandAck>(f)) {
    if (k->command == 246) ack_seen_ = true;
  }
}

bool HilEndpoint::shutdown(int timeout_ms) {
  mav::CommandLong cmd;
  cmd.command = 246;  // MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN
  cmd.param[0] = 2.0F;  // shut down the autopilot
  cmd.target_system = 1;
  cmd.target_component = 1;
  send(cmd);
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::array<std::uint8_t, 512> buf{};
  bool unused = false;
  while (!ack_seen_ && !port_.closed() && Clock::now() < end) {
    if (!port_.wait_readable(50)) continue;
    const std::size_t n = port_.read(buf);
    const std::span<const std::uint8_t> bytes(buf.data(), n);
    if (received_capture_ != nullptr) received_capture_->insert(received_capture_->end(), bytes.begin(), bytes.end());
    parser_.push(bytes, [&](const mav::Frame& f) { handle(f, 0, unused); });
  }
  return ack_seen_;
}

}  // namespace sim::hil
