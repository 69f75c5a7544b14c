// SPDX-License-Identifier: MIT
#include "sim/hil/hil_endpoint.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/core.h>

#include "firmware/hil/hil_actuator_mapping.hpp"
#include "firmware/hil/hil_sensor_input.hpp"
#include "firmware/perf/perf_report.hpp"
#include "shared/failure/failure_table.hpp"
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
double isa_pressure_pa(double alt_m) {
  return 101325.0 * std::pow(1.0 - 2.25577e-5 * alt_m, 5.25588);
}

std::string name_of(const mav::NamedValueFloat& m) {
  return std::string(m.name.data(), std::find(m.name.begin(), m.name.end(), '\0'));
}

/// The firmware's perf counters: `<short>_max` / `<short>_avg` of fw::kTaskBudgets' short names
/// (fw::HilLink::send_perf); other names would let a peer grow perf() without bound.
bool is_perf_name(const std::string& name) {
  if (!(name.ends_with("_max") || name.ends_with("_avg"))) return false;
  const std::string_view base = std::string_view(name).substr(0, name.size() - 4);
  return std::any_of(fw::kTaskBudgets.begin(), fw::kTaskBudgets.end(),
                     [&](const fw::TaskBudget& b) { return b.short_name == base; });
}

}  // namespace

std::string_view to_string(HilInputMode m) {
  return m == HilInputMode::Sensors ? "sensors" : "state";
}

std::uint16_t gps_eph_cm(const SensorNoise& n) {
  return saturate<std::uint16_t>(std::sqrt(2.0) * n.gps_pos_noise_m * 100.0);
}
std::uint16_t gps_epv_cm(const SensorNoise& n) {
  return saturate<std::uint16_t>(1.5 * n.gps_pos_noise_m * 100.0);
}

HilEndpoint::HilEndpoint(SocketPort& port, const HilEndpointConfig& config)
    : port_(port), cfg_(config) {
  projection_.set_origin(cfg_.home);
}

template <class M>
void HilEndpoint::send(const M& m) {
  send_with(encoder_, m);
}

template <class M>
void HilEndpoint::send_with(mav::FrameEncoder& enc, const M& m) {
  std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
  const std::size_t n = enc.encode(m, buf);
  const std::span<const std::uint8_t> frame(buf.data(), n);
  port_.write(frame);
  capture_into(sent_capture_, frame);
}

void HilEndpoint::capture_into(std::vector<std::uint8_t>* to, std::span<const std::uint8_t> bytes) {
  if (to == nullptr) return;
  const std::size_t room = cfg_.max_capture_bytes - std::min(cfg_.max_capture_bytes, to->size());
  const std::size_t n = std::min(room, bytes.size());
  to->insert(to->end(), bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
  stats_.capture_dropped_bytes += bytes.size() - n;
}

void HilEndpoint::notice(const std::string& line, std::uint64_t& count) {
  // The first few of a kind, then every 1000th: a flood stays readable and bounded.
  ++count;
  if (notice_ && (count <= 5 || count % 1000 == 0)) {
    notice_(count <= 5 ? line : line + fmt::format(" [{} so far]", count));
  }
}

LinkLoss HilEndpoint::loss() const {
  if (port_.closed()) return LinkLoss::Closed;
  if (first_reply_missed_) return LinkLoss::NoFirstReply;
  if (consecutive_timeouts_ >= cfg_.max_consecutive_timeouts) return LinkLoss::Timeouts;
  return LinkLoss::None;
}

std::string HilEndpoint::loss_text() const {
  switch (loss()) {
    case LinkLoss::None:
      return "link up";
    case LinkLoss::Closed:
      return "the firmware closed the connection (" + port_.close_reason() + ")";
    case LinkLoss::NoFirstReply:
      return fmt::format("no answer to the first state within {} ms (is the firmware running HIL?)",
                         std::max(cfg_.first_reply_timeout_ms, cfg_.reply_timeout_ms));
    case LinkLoss::Timeouts:
      return fmt::format("no answer to {} states in a row within {} ms each", consecutive_timeouts_,
                         cfg_.reply_timeout_ms);
  }
  return "?";
}

std::optional<ReportedFailure> parse_failure_text(std::string_view text) {
  // Reads a decimal without sign or leading zeros, at most `max` digits.
  const auto number = [&text](std::uint64_t& out, std::size_t max) {
    std::size_t n = 0;
    out = 0;
    while (n < text.size() && n < max && text[n] >= '0' && text[n] <= '9') {
      out = out * 10U + static_cast<std::uint64_t>(text[n] - '0');
      ++n;
    }
    const bool ok = n > 0 && !(n > 1 && text[0] == '0') &&
                    !(n < text.size() && text[n] >= '0' && text[n] <= '9');
    text.remove_prefix(n);
    return ok;
  };
  const auto literal = [&text](std::string_view lit) {
    if (!text.starts_with(lit)) return false;
    text.remove_prefix(lit.size());
    return true;
  };
  const auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  std::uint64_t t_ms = 0;
  std::uint64_t from = 0;
  std::uint64_t to = 0;
  if (!(literal("FAIL t_ms=") && number(t_ms, 15) && literal(" ") && number(from, 2) &&
        literal("->") && number(to, 2) && literal(" mask=0x") && text.size() == 2)) {
    return std::nullopt;
  }
  const int hi = hex(text[0]);
  const int lo = hex(text[1]);
  if (hi < 0 || lo < 0) return std::nullopt;
  const unsigned mask = static_cast<unsigned>(hi * 16 + lo);
  if (from >= fc::kMaxFailureStates || to >= fc::kMaxFailureStates ||
      mask >= (1U << fc::kActuatorCount)) {
    return std::nullopt;
  }
  return ReportedFailure{t_ms, static_cast<unsigned>(from), static_cast<unsigned>(to), mask};
}

void HilEndpoint::send_sensor(std::uint64_t now_us, const fc::VehicleState& state, double alt_msl) {
  mav::HilSensor sensor;
  sensor.time_usec = now_us;
  // Without a sensor sample every field is new each step (as PX4's Gazebo plugin sends them).
  sensor.fields_updated = mav::kHilSensorAllFields;
  if (sensors_ != nullptr) {
    const SensorSample& s = *sensors_;
    // Every field holds its sensor's latest sample; the bits name those new this step (the IMU's
    // every step), which are the samples the in-process SITL flight pushes to its estimator.
    namespace field = fw::hil_field;
    sensor.fields_updated =
        field::kAccel | field::kGyro | (s.mag_fresh ? field::kMag : 0U) |
        (s.baro_fresh ? field::kAbsPressure | field::kPressureAlt | field::kTemperature : 0U) |
        (s.airspeed_fresh ? field::kDiffPressure : 0U);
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
}

void HilEndpoint::send_gps_if_new(std::uint64_t now_us, const Eigen::Vector3d& pos,
                                  const Eigen::Vector3d& vel) {
  // The receiver's fixes; without a sensor sample a fix every gps_period_us.
  const bool due = sensors_ != nullptr ? sensors_->gps_fresh : now_us >= next_gps_us_;
  if (due) {
    next_gps_us_ = now_us + cfg_.gps_period_us;
    const Eigen::Vector3d gpos = sensors_ != nullptr ? sensors_->gps_pos_ned : pos;
    const Eigen::Vector3d gvel = sensors_ != nullptr ? sensors_->gps_vel_ned : vel;
    const fw::LocalProjection::Fix fix = projection_.to_fix(gpos);
    mav::HilGps gps;
    gps.time_usec = now_us;
    gps.lat = fix.lat_e7;
    gps.lon = fix.lon_e7;
    gps.alt = fix.alt_mm;
    gps.eph = cfg_.gps_eph_cm;
    gps.epv = cfg_.gps_epv_cm;
    const double ground_speed = gvel.head<2>().norm();
    gps.vel = saturate<std::uint16_t>(ground_speed * 100.0);
    gps.vn = saturate<std::int16_t>(gvel.x() * 100.0);
    gps.ve = saturate<std::int16_t>(gvel.y() * 100.0);
    gps.vd = saturate<std::int16_t>(gvel.z() * 100.0);
    double cog_deg = std::atan2(gvel.y(), gvel.x()) * 180.0 / kPi;
    if (cog_deg < 0.0) cog_deg += 360.0;
    gps.cog =
        ground_speed > 0.5 ? saturate<std::uint16_t>(std::fmod(cog_deg, 360.0) * 100.0) : 0xFFFF;
    gps.fix_type = cfg_.gps_fix_type;
    gps.satellites_visible = cfg_.gps_satellites;
    send(gps);
  }
}

void HilEndpoint::send_rc(std::uint64_t now_us, const hal::RcFrame& rc) {
  mav::RcChannels rcm;
  rcm.time_boot_ms = static_cast<std::uint32_t>(now_us / 1000U);
  rcm.chan_raw.fill(0xFFFF);  // UINT16_MAX: channel not present
  rcm.chancount = static_cast<std::uint8_t>(
      std::min<std::size_t>(rc.channel_count, mav::RcChannels::kChannels));
  for (std::size_t i = 0; i < rcm.chancount; ++i) rcm.chan_raw[i] = rc.pulse_us[i];
  send(rcm);
}

void HilEndpoint::send_state(std::uint64_t now_us, const fc::VehicleState& state,
                             const Eigen::Vector3d& pos, const Eigen::Vector3d& vel) {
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
}

fc::ActuatorCommands HilEndpoint::tick(std::uint64_t now_us, const fc::VehicleState& state,
                                       const hal::RcFrame& rc) {
  const Eigen::Vector3d pos = state.pos_ned.cast<double>();
  const Eigen::Vector3d vel = state.vel_ned.cast<double>();
  const double alt_msl = static_cast<double>(cfg_.home.alt_mm) * 1e-3 - pos.z();

  if (cfg_.gcs_heartbeat_until_us && now_us < *cfg_.gcs_heartbeat_until_us &&
      now_us >= next_gcs_heartbeat_us_) {
    next_gcs_heartbeat_us_ = now_us + 1'000'000;  // QGC: 1 Hz
    mav::Heartbeat hb;
    hb.type = static_cast<std::uint8_t>(mav::MavType::Gcs);
    hb.autopilot = static_cast<std::uint8_t>(mav::MavAutopilot::Invalid);
    hb.system_status = static_cast<std::uint8_t>(mav::MavState::Active);
    send_with(gcs_encoder_, hb);
    ++stats_.gcs_heartbeats;
  }

  if (cfg_.input == HilInputMode::Sensors) {
    send_gps_if_new(now_us, pos, vel);
    send_rc(now_us, rc);
    send_sensor(now_us, state, alt_msl);  // closes the step
  } else {
    send_rc(now_us, rc);
    send_state(now_us, state, pos, vel);  // closes the step
  }
  recent_states_us_[stats_.steps % recent_states_us_.size()] = now_us;
  last_state_us_ = now_us;
  ++stats_.steps;

  bool got = false;
  const bool first = stats_.steps == 1;
  const int timeout =
      first ? std::max(cfg_.first_reply_timeout_ms, cfg_.reply_timeout_ms) : cfg_.reply_timeout_ms;
  const std::uint64_t stale_before =
      stats_.stale_replies + stats_.duplicate_replies + stats_.rejected_replies;
  if (pump(timeout, now_us, got)) {
    consecutive_timeouts_ = 0;
  } else if (!port_.closed()) {
    ++stats_.timeouts;
    ++consecutive_timeouts_;  // hold the last commands, as a servo would
    if (first) first_reply_missed_ = true;
    notice(fmt::format("hil: step {} (t={:.3f} s): no actuator reply within {} ms ({} unusable "
                       "replies meanwhile); "
                       "holding the last commands ({} of {} in a row)",
                       stats_.steps, static_cast<double>(now_us) * 1e-6, timeout,
                       stats_.stale_replies + stats_.duplicate_replies + stats_.rejected_replies -
                           stale_before,
                       consecutive_timeouts_, cfg_.max_consecutive_timeouts),
           timeout_notices_);
  }
  return commands_;
}

bool HilEndpoint::pump(int timeout_ms, std::uint64_t now_us, bool& got_reply) {
  using Clock = std::chrono::steady_clock;  // only bounds the wait; never enters the simulation
  const auto end = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::array<std::uint8_t, 512> buf{};
  while (!got_reply && !port_.closed()) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
    if (left <= 0) break;
    if (!port_.wait_readable(static_cast<int>(std::min<long long>(left, 1'000'000)))) continue;
    receive(std::span<const std::uint8_t>(buf.data(), port_.read(buf)), now_us, got_reply);
  }
  return got_reply;
}

void HilEndpoint::receive(std::span<const std::uint8_t> bytes, std::uint64_t now_us,
                          bool& got_reply) {
  capture_into(received_capture_, bytes);
  parser_.push(bytes, [&](const mav::Frame& f) { handle(f, now_us, got_reply); });
}

void HilEndpoint::handle_reply(const mav::Frame& f, std::uint64_t now_us, bool& got_reply) {
  const mav::HilActuatorControls a = *mav::decode<mav::HilActuatorControls>(f);
  if (last_reply_us_ && a.time_usec == *last_reply_us_) {
    ++stats_.duplicate_replies;  // this step (or an earlier one) is answered already
    return;
  }
  if (a.time_usec > now_us) {
    ++stats_.rejected_replies;  // a time never sent
    return;
  }
  if (a.time_usec != now_us) {
    ++stats_.stale_replies;  // late: for a step that timed out
    return;
  }
  last_reply_us_ = now_us;
  got_reply = true;  // answered; usable or not, the wait for this step is over
  fc::ActuatorCommands c;
  if (!fw::from_hil_controls(a.controls, c)) {
    ++stats_.rejected_replies;  // unusable: hold the last commands
    return;
  }
  commands_ = c;
  ++stats_.replies;
}

void HilEndpoint::handle_text(const mav::Frame& f) {
  const mav::Statustext t = *mav::decode<mav::Statustext>(f);
  ++stats_.statustexts;
  const std::string text(t.text.data(), std::find(t.text.begin(), t.text.end(), '\0'));
  if (texts_.size() < cfg_.max_texts) {
    texts_.push_back(text);
  } else {
    ++stats_.texts_dropped;
  }
  if (!text.starts_with("FAIL")) return;
  // A failure event of this flight: the firmware's format and severity, at the time of a state
  // sent lately, after the last event (the chain reports at most one per tick).
  const std::optional<ReportedFailure> r = parse_failure_text(text);
  bool ok = r.has_value() && t.severity == static_cast<std::uint8_t>(mav::MavSeverity::Warning);
  if (ok) {
    const std::size_t sent =
        static_cast<std::size_t>(std::min<std::uint64_t>(stats_.steps, recent_states_us_.size()));
    ok = std::any_of(recent_states_us_.begin(),
                     recent_states_us_.begin() + static_cast<std::ptrdiff_t>(sent),
                     [&](std::uint64_t us) { return us / 1000U == r->time_ms; }) &&
         (!last_failure_ms_ || r->time_ms > *last_failure_ms_);
  }
  if (!ok) {
    ++stats_.bad_failure_texts;
    notice(fmt::format("hil: ignored STATUSTEXT '{}' (not a failure event of this flight)", text),
           text_notices_);
    return;
  }
  last_failure_ms_ = r->time_ms;
  failures_.push_back(*r);
}

void HilEndpoint::handle(const mav::Frame& f, std::uint64_t now_us, bool& got_reply) {
  if (f.msgid == mav::HilActuatorControls::kId && mav::decode<mav::HilActuatorControls>(f)) {
    handle_reply(f, now_us, got_reply);
  } else if (const auto v = mav::decode<mav::NamedValueFloat>(f)) {
    const std::string name = name_of(*v);
    const auto as_uint = [](float x) {
      return std::isfinite(x) && x >= 0.0F ? static_cast<unsigned>(x) : 0U;
    };
    if (name == "MIS_IDX") {
      status_.mission_index = as_uint(v->value);
    } else if (name == "MIS_DONE") {
      status_.mission_finished = v->value != 0.0F;
    } else if (name == "FAIL_MASK") {
      status_.failure_mask = static_cast<std::uint8_t>(as_uint(v->value));
    } else if (name == "FAIL_ST") {
      // the state number; the mask above is what the runner uses
    } else if (is_perf_name(name)) {
      ++stats_.perf_values;
      perf_[name] = v->value;
    } else {
      ++stats_.ignored_values;
    }
  } else if (f.msgid == mav::Statustext::kId && mav::decode<mav::Statustext>(f)) {
    handle_text(f);
  } else if (mav::decode<mav::Heartbeat>(f)) {
    ++stats_.heartbeats;
  } else if (const auto k = mav::decode<mav::CommandAck>(f)) {
    if (k->command == 246) ack_seen_ = true;
  }
}

bool HilEndpoint::shutdown() {
  mav::CommandLong cmd;
  cmd.command = 246;    // MAV_CMD_PREFLIGHT_REBOOT_SHUTDOWN
  cmd.param[0] = 2.0F;  // shut down the autopilot
  cmd.target_system = 1;
  cmd.target_component = 1;
  send(cmd);
  if (link_lost()) return false;  // nobody to wait for
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::milliseconds(cfg_.reply_timeout_ms);
  std::array<std::uint8_t, 512> buf{};
  bool unused = false;
  while (!ack_seen_ && !port_.closed() && Clock::now() < end) {
    if (!port_.wait_readable(50)) continue;
    receive(std::span<const std::uint8_t>(buf.data(), port_.read(buf)), last_state_us_, unused);
  }
  return ack_seen_;
}

}  // namespace sim::hil
