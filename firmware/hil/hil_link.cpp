// SPDX-License-Identifier: MIT
#include "firmware/hil/hil_link.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/hil/hil_actuator_mapping.hpp"
#include "shared/mavlink/command_ack.hpp"
#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/heartbeat.hpp"
#include "shared/mavlink/hil_actuator_controls.hpp"
#include "shared/mavlink/hil_rc_inputs_raw.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"
#include "shared/mavlink/mav_enums.hpp"
#include "shared/mavlink/named_value_float.hpp"
#include "shared/mavlink/rc_channels.hpp"
#include "shared/mavlink/statustext.hpp"

namespace fw {
namespace {

namespace mav = fc::mavlink;

constexpr float kCmToM = 0.01F;
constexpr float kMilliGToMps2 = 9.80665e-3F;
constexpr std::uint16_t kRcUnused = 0xFFFF;  ///< RC_CHANNELS: channel not present
constexpr std::uint16_t kRcMaxPulseUs = 3000;

bool finite(float v) {
  return std::isfinite(v);
}

/// Appends decimal `v` to `out` at `n`.
void put_dec(std::span<char> out, std::size_t& n, std::uint64_t v) {
  std::array<char, 20> digits{};
  std::size_t k = 0;
  do {
    digits[k++] = static_cast<char>('0' + v % 10U);
    v /= 10U;
  } while (v != 0U && k < digits.size());
  while (k > 0 && n < out.size()) out[n++] = digits[--k];
}
void put_str(std::span<char> out, std::size_t& n, std::string_view s) {
  for (char c : s) {
    if (n < out.size()) out[n++] = c;
  }
}
void put_hex2(std::span<char> out, std::size_t& n, std::uint8_t v) {
  constexpr std::string_view kDigits = "0123456789abcdef";
  put_str(out, n, "0x");
  if (n < out.size()) out[n++] = kDigits[v >> 4U];
  if (n < out.size()) out[n++] = kDigits[v & 0x0FU];
}

/// RC pulse as received: 0 (absent) for the "unused" marker and for values no receiver produces.
std::uint16_t pulse(std::uint16_t raw) {
  return raw == kRcUnused || raw > kRcMaxPulseUs ? 0 : raw;
}

}  // namespace

bool HilLink::receive(std::span<const std::uint8_t> bytes) {
  const std::uint32_t before = stats_.steps;
  parser_.push(bytes, [this](const mav::Frame& f) { handle(f); });
  return stats_.steps != before;
}

void HilLink::reject(HilReject why) {
  last_reject_ = why;
  if (why == HilReject::Stale) {
    ++stats_.stale;
  } else {
    ++stats_.rejected;
  }
}

void HilLink::handle(const mav::Frame& f) {
  switch (f.msgid) {
    case mav::HilStateQuaternion::kId:
      on_state(f);
      break;
    case mav::HilSensor::kId:
      on_sensor(f);
      break;
    case mav::HilGps::kId:
      on_gps(f);
      break;
    case mav::RcChannels::kId:
      on_rc_channels(f);
      break;
    case mav::HilRcInputsRaw::kId:
      on_rc_inputs_raw(f);
      break;
    case mav::CommandLong::kId:
      on_command(f);
      break;
    case mav::Heartbeat::kId:
      on_heartbeat(f);
      break;
    default:
      if (gcs_ == nullptr || !gcs_->handle(f, encoder_)) ++stats_.ignored;
      break;
  }
}

void HilLink::on_state(const mav::Frame& f) {
  const mav::HilStateQuaternion m = *mav::decode<mav::HilStateQuaternion>(f);
  const auto& qa = m.attitude_quaternion;
  if (!(finite(qa[0]) && finite(qa[1]) && finite(qa[2]) && finite(qa[3]) && finite(m.rollspeed) &&
        finite(m.pitchspeed) && finite(m.yawspeed))) {
    reject(HilReject::NonFinite);
    return;
  }
  const Eigen::Quaternionf q(qa[0], qa[1], qa[2], qa[3]);
  // A unit quaternion sent as float32 is within 1e-6 of norm 1; far off means a broken sender.
  if (std::fabs(q.squaredNorm() - 1.0F) > 1e-3F) {
    reject(HilReject::BadQuaternion);
    return;
  }
  if (std::abs(m.lat) > 900'000'000 || std::abs(m.lon) > 1'800'000'000) {
    reject(HilReject::OutOfRange);
    return;
  }
  if (stats_.states > 0 && m.time_usec <= last_state_us_) {
    reject(HilReject::Stale);
    return;
  }
  if (input_ == HilInput::Undecided) input_ = HilInput::State;
  last_state_us_ = m.time_usec;
  ++stats_.states;
  if (input_ != HilInput::State) return;  // sensor mode: the estimate flies, not this
  const LocalProjection::Fix fix{m.lat, m.lon, m.alt};
  // Home is the first fix (PX4 takes its local origin from the first fix the same way).
  if (!projection_.has_origin()) projection_.set_origin(fix);

  fc::VehicleState s;
  s.time_us = m.time_usec;
  s.q_nb = q;
  s.rates_b = {m.rollspeed, m.pitchspeed, m.yawspeed};
  s.pos_ned = projection_.to_ned(fix);
  s.vel_ned = Eigen::Vector3f(static_cast<float>(m.vx), static_cast<float>(m.vy),
                              static_cast<float>(m.vz)) *
              kCmToM;
  s.accel_b = Eigen::Vector3f(static_cast<float>(m.xacc), static_cast<float>(m.yacc),
                              static_cast<float>(m.zacc)) *
              kMilliGToMps2;
  s.airspeed_ias = static_cast<float>(m.ind_airspeed) * kCmToM;
  s.airspeed_tas = static_cast<float>(m.true_airspeed) * kCmToM;
  s.airspeed_valid = true;  // the wire has no "invalid" for airspeed; the simulator always has one
  s.landed = -s.pos_ned.z() < kLandedHeightM;
  state_ = s;
  fix_ = fix;
  step_time_us_ = m.time_usec;
  ++stats_.steps;
  pending_step_ = true;
}

void HilLink::on_sensor(const mav::Frame& f) {
  const mav::HilSensor m = *mav::decode<mav::HilSensor>(f);
  if (const HilReject why = check_hil_sensor(m); why != HilReject::None) {
    reject(why);
    return;
  }
  const bool first = stats_.sensors == 0;
  if (!first && m.time_usec <= last_sensor_us_) {
    reject(HilReject::Stale);
    return;
  }
  // The IMU sample spans the time since the last one (a base tick for the first), at most
  // kMaxImuDtUs: a longer gap (the simulator paused) is not integrated as one step.
  const std::uint64_t dt_us =
      first ? fc::kBaseTickUs : std::min<std::uint64_t>(m.time_usec - last_sensor_us_, kMaxImuDtUs);
  if (input_ == HilInput::Undecided) input_ = HilInput::Sensors;
  // A step not taken before the next one came (a caller feeding several at once; the board's
  // poll stops at each step) is converted now: the land detector sees every step, in order.
  if (!step_converted_) convert_sensor_step();
  sensor_ = m;
  last_sensor_us_ = m.time_usec;
  ++stats_.sensors;
  if (input_ != HilInput::Sensors) return;  // state mode: kept, not flown
  // Stored as received; take_sensor_input() converts it, outside the parser's time.
  step_imu_dt_us_ = dt_us;
  step_gps_new_ = gps_new_;
  if (gps_new_) step_gps_ = gps_;  // a later HIL_GPS replaces gps_ before the step is taken
  step_converted_ = false;
  gps_new_ = false;
  step_time_us_ = m.time_usec;
  ++stats_.steps;
  pending_step_ = true;
}

SensorInput& HilLink::take_sensor_input() {
  if (!step_converted_) convert_sensor_step();
  return sensor_input_;
}

void HilLink::convert_sensor_step() {
  // The home of a fused fix was set when it arrived and never moves: converting now or in the
  // frame handler gives the same numbers.
  SensorInput in =
      hil_sensor_input(sensor_, static_cast<float>(step_imu_dt_us_) * 1e-6F,
                       step_gps_new_ ? &step_gps_ : nullptr, projection_, land_detector_.landed());
  in.landed = land_detector_.update(in);
  sensor_input_ = in;
  step_converted_ = true;
}

void HilLink::on_gps(const mav::Frame& f) {
  const mav::HilGps m = *mav::decode<mav::HilGps>(f);
  if (const HilReject why = check_hil_gps(m); why != HilReject::None) {
    reject(why);
    return;
  }
  gps_ = m;
  ++stats_.gps;
  if (!hil_gps_usable(m)) {
    ++stats_.gps_unusable;  // kept (telemetry), not fused
    return;
  }
  // Home is the first fix, of a usable HIL_GPS or a state (as PX4 takes its local origin).
  if (!projection_.has_origin()) projection_.set_origin({m.lat, m.lon, m.alt});
  gps_new_ = true;
}

void HilLink::set_estimate(std::uint64_t time_us, const fc::VehicleState& s) {
  state_ = s;
  state_.time_us = time_us;  // the step's: the simulator matches the reply to it
  if (projection_.has_origin()) fix_ = projection_.to_fix(s.pos_ned.cast<double>());
}

void HilLink::on_rc_channels(const mav::Frame& f) {
  const mav::RcChannels m = *mav::decode<mav::RcChannels>(f);
  if (m.chancount > mav::RcChannels::kChannels) {
    reject(HilReject::OutOfRange);
    return;
  }
  hal::RcFrame rc;
  rc.time_us = static_cast<std::uint64_t>(m.time_boot_ms) * 1000U;
  rc.channel_count = m.chancount;
  for (std::size_t i = 0; i < m.chancount; ++i) rc.pulse_us[i] = pulse(m.chan_raw[i]);
  rc_ = rc;
  ++stats_.rc_frames;
}

void HilLink::on_rc_inputs_raw(const mav::Frame& f) {
  const mav::HilRcInputsRaw m = *mav::decode<mav::HilRcInputsRaw>(f);
  hal::RcFrame rc;
  rc.time_us = m.time_usec;
  // All twelve fields are always on the wire; the channel count is up to the last one in use.
  for (std::size_t i = 0; i < mav::HilRcInputsRaw::kChannels; ++i) {
    rc.pulse_us[i] = pulse(m.chan_raw[i]);
    if (rc.pulse_us[i] != 0) rc.channel_count = static_cast<std::uint8_t>(i + 1);
  }
  rc_ = rc;
  ++stats_.rc_frames;
}

void HilLink::on_command(const mav::Frame& f) {
  const mav::CommandLong m = *mav::decode<mav::CommandLong>(f);
  const mav::LinkAddress self = encoder_.address();
  if ((m.target_system != 0 && m.target_system != self.system_id) ||
      (m.target_component != 0 && m.target_component != self.component_id)) {
    ++stats_.ignored;
    return;
  }
  ++stats_.commands;
  mav::MavResult result = mav::MavResult::Unsupported;
  if (m.command == kCmdRebootShutdown) {
    if (m.param[0] == 2.0F) {  // 2 = shut down: the simulator ends the HIL session
      shutdown_ = true;
      result = mav::MavResult::Accepted;
    } else {
      result = mav::MavResult::Denied;
    }
  } else if (gcs_ != nullptr) {
    result = gcs_->on_command(m, encoder_);
  }
  if (ack_count_ < acks_.size()) {
    acks_[ack_count_++] = Ack{m.command, static_cast<std::uint8_t>(result), f.source.system_id,
                              f.source.component_id};
  } else {
    ++stats_.acks_dropped;  // the requester retries (QGC: 3 times)
  }
}

void HilLink::on_heartbeat(const mav::Frame& f) {
  const mav::Heartbeat m = *mav::decode<mav::Heartbeat>(f);
  if (m.type == static_cast<std::uint8_t>(mav::MavType::Gcs)) {
    ++stats_.gcs_heartbeats;
    if (gcs_ != nullptr) gcs_->on_gcs_heartbeat();
  } else {
    ++stats_.ignored;
  }
}

HilLink::Encoded HilLink::encode_actuators(std::uint64_t time_us, const fc::ActuatorCommands& c,
                                           bool armed) {
  mav::HilActuatorControls m;
  m.time_usec = time_us;
  m.flags = 1;  // lock-step: the simulator waits for this message before it steps
  m.controls = to_hil_controls(c);
  m.mode = armed ? mav::mode_flag::kSafetyArmed : 0;
  Encoded e;
  e.length = encoder_.encode(m, e.bytes);
  return e;
}

HilLink::Encoded HilLink::encode_heartbeat(bool armed, fc::NavState nav) {
  mav::Heartbeat m;
  m.type = static_cast<std::uint8_t>(mav::MavType::FixedWing);
  m.autopilot = static_cast<std::uint8_t>(mav::MavAutopilot::Px4);
  m.custom_mode = GcsServer::custom_mode(nav);
  m.base_mode = GcsServer::base_mode(nav, armed);
  const mav::MavState st = armed ? mav::MavState::Active : mav::MavState::Standby;
  m.system_status = static_cast<std::uint8_t>(st);
  Encoded e;
  e.length = encoder_.encode(m, e.bytes);
  return e;
}

HilLink::Encoded HilLink::encode_statustext(std::uint8_t severity, std::string_view text) {
  mav::Statustext m;
  m.severity = severity;
  const std::size_t n = std::min(text.size(), m.text.size());
  std::copy_n(text.begin(), n, m.text.begin());
  Encoded e;
  e.length = encoder_.encode(m, e.bytes);
  return e;
}

HilLink::Encoded HilLink::encode_failure_event(const fc::FailureEvent& ev) {
  std::array<char, mav::Statustext::kTextLength> text{};
  std::size_t n = 0;
  const fc::ChainTransition& t = ev.transition;
  put_str(text, n, "FAIL t_ms=");
  put_dec(text, n, t.time_us / 1000U);
  put_str(text, n, " ");
  put_dec(text, n, t.from);
  put_str(text, n, "->");
  put_dec(text, n, t.to);
  put_str(text, n, " mask=");
  put_hex2(text, n, t.mask);
  return encode_statustext(static_cast<std::uint8_t>(mav::MavSeverity::Warning),
                           std::string_view(text.data(), n));
}

HilLink::Encoded HilLink::encode_failsafe_event(const fc::FailsafeEvent& ev) {
  std::array<char, mav::Statustext::kTextLength> text{};
  std::size_t n = 0;
  put_str(text, n, "FS t_ms=");
  put_dec(text, n, ev.time_us / 1000U);
  put_str(text, n, " ");
  put_str(text, n, fc::to_string(ev.from));
  put_str(text, n, "->");
  put_str(text, n, fc::to_string(ev.to));
  put_str(text, n, " lost=");
  put_hex2(text, n, ev.causes_after);
  const mav::MavSeverity sev =
      ev.causes_after != 0 ? mav::MavSeverity::Critical : mav::MavSeverity::Info;
  return encode_statustext(static_cast<std::uint8_t>(sev), std::string_view(text.data(), n));
}

HilLink::Encoded HilLink::encode_state_loss(fc::LossChange change, std::uint64_t board_us) {
  std::array<char, mav::Statustext::kTextLength> text{};
  std::size_t n = 0;
  put_str(text, n, "FS board_ms=");
  put_dec(text, n, board_us / 1000U);
  const bool lost = change == fc::LossChange::Lost;
  put_str(text, n, lost ? " HIL state lost, outputs safe" : " HIL state back");
  const mav::MavSeverity sev = lost ? mav::MavSeverity::Critical : mav::MavSeverity::Info;
  return encode_statustext(static_cast<std::uint8_t>(sev), std::string_view(text.data(), n));
}

HilLink::Encoded HilLink::encode_named_value(std::uint64_t time_us, std::string_view name,
                                             float value) {
  mav::NamedValueFloat m;
  m.time_boot_ms = static_cast<std::uint32_t>(time_us / 1000U);
  m.value = value;
  std::copy_n(name.begin(), std::min(name.size(), m.name.size()), m.name.begin());
  return encode_named_value(m);
}

HilLink::Encoded HilLink::encode_named_value(const mav::NamedValueFloat& m) {
  Encoded e;
  e.length = encoder_.encode(m, e.bytes);
  return e;
}

HilLink::Encoded HilLink::encode_ack(const Ack& a) {
  mav::CommandAck m;
  m.command = a.command;
  m.result = a.result;
  m.target_system = a.target_system;
  m.target_component = a.target_component;
  Encoded e;
  e.length = encoder_.encode(m, e.bytes);
  return e;
}

}  // namespace fw
