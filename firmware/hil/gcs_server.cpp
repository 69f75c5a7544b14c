// SPDX-License-Identifier: MIT
#include "firmware/hil/gcs_server.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "shared/control/mission_controller.hpp"
#include "shared/control/position_params.hpp"
#include "shared/core/angle_units.hpp"
#include "shared/mavlink/param_protocol.hpp"
#include "shared/mavlink/statustext.hpp"
#include "shared/mavlink/telemetry.hpp"
#include "shared/params/param_store.hpp"

namespace fw {
namespace {

namespace mav = fc::mavlink;
using mav::MavMissionResult;

constexpr std::uint8_t kMissionTypeMission =
    static_cast<std::uint8_t>(mav::MavMissionType::Mission);
constexpr std::uint64_t kSysStatusPeriodUs = 1'000'000;      // PX4 normal mode: 1 Hz
constexpr std::uint64_t kAttitudePeriodUs = 1'000'000 / 15;  // 15 Hz
constexpr std::uint64_t kPositionPeriodUs = 200'000;         // 5 Hz
constexpr std::uint64_t kHudPeriodUs = 250'000;              // 4 Hz

template <class M>
M read(const mav::Frame& f) {
  return *mav::decode<M>(f);
}

/// Value on the wire: INT32 bytewise in the float (PX4 send_param), REAL32 as is.
float wire_value(const fc::ParamDef& d, float v) {
  if (d.type == fc::ParamType::Int32) return std::bit_cast<float>(static_cast<std::int32_t>(v));
  return v;
}
std::uint8_t wire_type(const fc::ParamDef& d) {
  return static_cast<std::uint8_t>(d.type == fc::ParamType::Int32 ? mav::MavParamType::Int32
                                                                  : mav::MavParamType::Real32);
}

bool positional(std::uint16_t command) {
  return command != static_cast<std::uint16_t>(fc::MissionCommand::ReturnToLaunch) &&
         command != static_cast<std::uint16_t>(fc::MissionCommand::DoJump) &&
         command != static_cast<std::uint16_t>(fc::MissionCommand::ChangeSpeed);
}

/// A DO_* item's whole-number parameter (PX4 v1.10 stores DO_JUMP's as unsigned 16-bit).
bool whole_u16(float v) {
  return std::isfinite(v) && v >= 0.0F && v <= 65535.0F && v == std::floor(v);
}

MavMissionResult result_of(fc::MissionError e) {
  switch (e) {
    case fc::MissionError::None:
      return MavMissionResult::Accepted;
    case fc::MissionError::TooLong:
      return MavMissionResult::NoSpace;
    case fc::MissionError::UnsupportedCommand:
      return MavMissionResult::Unsupported;
    case fc::MissionError::BadRadius:
      return MavMissionResult::InvalidParam3;
    case fc::MissionError::BadTime:
    case fc::MissionError::BadPitch:
    case fc::MissionError::JumpTarget:
    case fc::MissionError::JumpLoop:
    case fc::MissionError::JumpToLand:
      return MavMissionResult::InvalidParam1;
    case fc::MissionError::TooManyJumps:
      return MavMissionResult::NoSpace;
    case fc::MissionError::BadAltitude:
      return MavMissionResult::InvalidParam7;
    case fc::MissionError::NotFinite:
    case fc::MissionError::LandNoApproach:  // PX4's feasibility check: the mission is invalid
    case fc::MissionError::LandApproach:
    case fc::MissionError::AfterLand:
      break;
  }
  return MavMissionResult::Invalid;
}

/// Decimal digits of `v` into `buf`; the view of them.
std::string_view decimal(std::array<char, 10>& buf, std::size_t v) {
  std::size_t n = buf.size();
  do {
    buf[--n] = static_cast<char>('0' + v % 10U);
    v /= 10U;
  } while (v != 0U && n > 0);
  return {buf.data() + n, buf.size() - n};
}

std::int16_t cm(float m) {
  return static_cast<std::int16_t>(std::clamp(std::lround(m * 100.0F), -32767L, 32767L));
}

}  // namespace

MavMissionResult to_local(const GcsMissionItem& in, const LocalProjection& home,
                          fc::MissionItem& out) {
  switch (in.command) {
    case static_cast<std::uint16_t>(fc::MissionCommand::Waypoint):
    case static_cast<std::uint16_t>(fc::MissionCommand::LoiterUnlimited):
    case static_cast<std::uint16_t>(fc::MissionCommand::LoiterTime):
    case static_cast<std::uint16_t>(fc::MissionCommand::ReturnToLaunch):
    case static_cast<std::uint16_t>(fc::MissionCommand::Takeoff):
    case static_cast<std::uint16_t>(fc::MissionCommand::Land):
      break;
    case static_cast<std::uint16_t>(fc::MissionCommand::DoJump):
      // PX4 v1.10 takes DO_* items in MAV_FRAME_MISSION only; param 1 the item's sequence number,
      // param 2 the repeat count.
      if (in.frame != mav::mav_frame::kMission) return MavMissionResult::Unsupported;
      if (!whole_u16(in.param[0])) return MavMissionResult::InvalidParam1;
      if (!whole_u16(in.param[1])) return MavMissionResult::InvalidParam2;
      out = fc::MissionItem{};
      out.command = fc::MissionCommand::DoJump;
      out.jump_target = static_cast<std::uint16_t>(in.param[0]);
      out.jump_repeat = static_cast<std::uint16_t>(in.param[1]);
      return MavMissionResult::Accepted;
    case static_cast<std::uint16_t>(fc::MissionCommand::ChangeSpeed):
      // As a .plan is read: param 1 the speed type (0 airspeed, 1 ground speed, flown as an
      // airspeed by a v1.10 fixed wing), param 2 the speed (<= 0: no change), a throttle change
      // (param 3) without a speed is not simulated.
      if (in.frame != mav::mav_frame::kMission) return MavMissionResult::Unsupported;
      if (!std::isnan(in.param[0]) && in.param[0] != 0.0F && in.param[0] != 1.0F)
        return MavMissionResult::InvalidParam1;
      if (!std::isfinite(in.param[1]) || in.param[1] > 1000.0F)
        return MavMissionResult::InvalidParam2;
      if (in.param[1] <= 0.0F && std::isfinite(in.param[2]) && in.param[2] > 0.0F)
        return MavMissionResult::InvalidParam3;
      out = fc::MissionItem{};
      out.command = fc::MissionCommand::ChangeSpeed;
      out.speed_m_s = in.param[1] > 0.0F ? in.param[1] : -1.0F;
      return MavMissionResult::Accepted;
    default:
      return MavMissionResult::Unsupported;  // PX4 v1.10 answers an unknown command so too
  }
  out = fc::MissionItem{};
  out.command = static_cast<fc::MissionCommand>(in.command);
  if (positional(in.command)) {
    float above_home = in.z;
    switch (in.frame) {
      case mav::mav_frame::kGlobalRelativeAlt:
      case mav::mav_frame::kGlobalRelativeAltInt:
      case mav::mav_frame::kGlobalTerrainAlt:  // flat simulated ground: terrain = home's height
      case mav::mav_frame::kGlobalTerrainAltInt:
        break;
      case mav::mav_frame::kGlobal:
      case mav::mav_frame::kGlobalInt:
        above_home = in.z - static_cast<float>(home.origin().alt_mm) / 1000.0F;  // exact in m
        break;
      default:
        return MavMissionResult::UnsupportedFrame;
    }
    if (std::abs(in.x) > 900'000'000) return MavMissionResult::InvalidParam5X;
    if (std::abs(in.y) > 1'800'000'000) return MavMissionResult::InvalidParam6Y;
    const Eigen::Vector3f ned = home.to_ned({in.x, in.y, 0});
    out.north_m = ned.x();
    out.east_m = ned.y();
    out.alt_m = above_home;
  }
  const auto cmd = static_cast<fc::MissionCommand>(in.command);
  if (cmd == fc::MissionCommand::Waypoint) out.acceptance_radius_m = in.param[1];
  if (cmd == fc::MissionCommand::LoiterUnlimited || cmd == fc::MissionCommand::LoiterTime) {
    out.loiter_radius_m = in.param[2];
  }
  if (cmd == fc::MissionCommand::LoiterTime) out.loiter_time_s = in.param[0];
  // NAV_TAKEOFF param 1: the climbout's minimum pitch in degrees (NaN: unset, PX4's 10 deg).
  if (cmd == fc::MissionCommand::Takeoff && !std::isnan(in.param[0])) {
    out.takeoff_pitch_rad = in.param[0] * fc::kDegToRad<float>;
  }
  return MavMissionResult::Accepted;
}

GcsMissionCheck check_uploaded(std::span<const GcsMissionItem> in, const LocalProjection& home,
                               const fc::MissionConfig& config, std::span<fc::MissionItem> out) {
  if (in.empty()) return {MavMissionResult::Invalid, 0, fc::MissionError::None};
  if (in.size() > out.size())
    return {MavMissionResult::NoSpace, out.size(), fc::MissionError::None};
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (const MavMissionResult r = to_local(in[i], home, out[i]); r != MavMissionResult::Accepted) {
      return {r, i, fc::MissionError::None};
    }
  }
  const fc::MissionCheck c = fc::check_mission(out.first(in.size()), config);
  if (!c.ok()) return {result_of(c.error), c.index, c.error};
  return {};
}

std::string_view short_reason(const GcsMissionCheck& c) {
  switch (c.error) {
    case fc::MissionError::None:
      break;
    case fc::MissionError::TooLong:
      return "too many items";
    case fc::MissionError::NotFinite:
      return "not a finite number";
    case fc::MissionError::UnsupportedCommand:
      return "command not flown";
    case fc::MissionError::BadRadius:
      return "radius out of range";
    case fc::MissionError::BadTime:
      return "loiter time < 0";
    case fc::MissionError::BadAltitude:
      return "below home";
    case fc::MissionError::LandNoApproach:
      return "land needs a waypoint";
    case fc::MissionError::LandApproach:
      return "adjust landing approach";  // PX4's words
    case fc::MissionError::AfterLand:
      return "item after land";
    case fc::MissionError::JumpTarget:
      return "jump target out of range";
    case fc::MissionError::JumpLoop:
      return "jump loop flies nothing";
    case fc::MissionError::JumpToLand:
      return "jump onto land";
    case fc::MissionError::TooManyJumps:
      return "too many jumps";
    case fc::MissionError::BadPitch:
      return "take-off pitch out of range";
  }
  switch (c.result) {
    case MavMissionResult::Accepted:
      return "ok";
    case MavMissionResult::UnsupportedFrame:
      return "frame not supported";
    case MavMissionResult::Unsupported:
      return "command not supported";
    case MavMissionResult::NoSpace:
      return "too many items";
    case MavMissionResult::InvalidParam5X:
      return "latitude out of range";
    case MavMissionResult::InvalidParam6Y:
      return "longitude out of range";
    case MavMissionResult::InvalidParam1:
      return "param 1 out of range";
    case MavMissionResult::InvalidParam2:
      return "param 2 out of range";
    case MavMissionResult::InvalidParam3:
      return "param 3 out of range";
    default:
      break;
  }
  return "no mission items";
}

template <mav::Message M>
bool GcsServer::push(const M& m) {
  if (outbox_len_ + mav::kMaxFrameLength > outbox_.size()) {
    ++stats_.outbox_dropped;
    return false;
  }
  outbox_len_ += encoder_->encode(
      m, std::span<std::uint8_t>(outbox_.data() + outbox_len_, outbox_.size() - outbox_len_));
  return true;
}

void GcsServer::statustext(mav::MavSeverity sev, std::string_view a, std::string_view b,
                           std::string_view c, std::string_view d) {
  mav::Statustext m;
  m.severity = static_cast<std::uint8_t>(sev);
  std::size_t n = 0;
  for (std::string_view part : {a, b, c, d}) {
    for (char ch : part) {
      if (n < m.text.size()) m.text[n++] = ch;
    }
  }
  push(m);
}

bool GcsServer::addressed_to_us(std::uint8_t system, std::uint8_t component) const {
  const mav::LinkAddress self = encoder_->address();
  return (system == 0 || system == self.system_id) &&
         (component == 0 || component == self.component_id);
}

bool GcsServer::handle(const mav::Frame& f, mav::FrameEncoder& enc) {
  encoder_ = &enc;
  switch (f.msgid) {
    case mav::ParamRequestRead::kId:
      on_param_request_read(f);
      break;
    case mav::ParamRequestList::kId:
      on_param_request_list(f);
      break;
    case mav::ParamSet::kId:
      on_param_set(f);
      break;
    case mav::MissionCount::kId:
      on_mission_count(f);
      break;
    case mav::MissionItemInt::kId:
      on_mission_item(f);
      break;
    case mav::MissionRequestList::kId:
      on_mission_request_list(f);
      break;
    case mav::MissionRequestInt::kId: {
      const auto m = read<mav::MissionRequestInt>(f);
      on_mission_request(m.seq, m.mission_type, m.target_system, m.target_component);
      break;
    }
    case mav::MissionRequest::kId: {
      const auto m = read<mav::MissionRequest>(f);
      on_mission_request(m.seq, m.mission_type, m.target_system, m.target_component);
      break;
    }
    case mav::MissionClearAll::kId:
      on_mission_clear(f);
      break;
    case mav::MissionAck::kId:
      break;  // the end of a download: nothing is pending on our side
    default:
      return false;
  }
  gcs_seen_ = true;
  return true;
}

// ---- parameters ----

void GcsServer::send_param(std::size_t index) {
  const fc::ParamDef& d = params_->defs()[index];
  mav::ParamValue m;
  m.param_value = wire_value(d, params_->value(index));
  m.param_count = static_cast<std::uint16_t>(params_->defs().size());
  m.param_index = static_cast<std::uint16_t>(index);
  m.param_id = mav::to_char_field<16>(d.name);
  m.param_type = wire_type(d);
  if (push(m)) ++stats_.param_values_sent;
}

void GcsServer::on_param_request_list(const mav::Frame& f) {
  const auto m = read<mav::ParamRequestList>(f);
  if (params_ == nullptr || !addressed_to_us(m.target_system, m.target_component)) {
    ++stats_.ignored;
    return;
  }
  param_next_ = 0;  // a new request restarts the list (QGC re-requests after a time-out)
}

void GcsServer::on_param_request_read(const mav::Frame& f) {
  const auto m = read<mav::ParamRequestRead>(f);
  if (params_ == nullptr || !addressed_to_us(m.target_system, m.target_component)) {
    ++stats_.ignored;
    return;
  }
  std::optional<std::size_t> i;
  if (m.param_index >= 0) {
    if (static_cast<std::size_t>(m.param_index) < params_->defs().size()) {
      i = static_cast<std::size_t>(m.param_index);
    }
  } else {
    i = params_->find(mav::char_field_view(m.param_id));
  }
  if (!i) {
    statustext(mav::MavSeverity::Error, "param: no such parameter ",
               mav::char_field_view(m.param_id));
    return;
  }
  send_param(*i);
}

void GcsServer::on_param_set(const mav::Frame& f) {
  const auto m = read<mav::ParamSet>(f);
  if (params_ == nullptr || !addressed_to_us(m.target_system, m.target_component)) {
    ++stats_.ignored;
    return;
  }
  const std::string_view name = mav::char_field_view(m.param_id);
  const std::optional<std::size_t> i = params_->find(name);
  if (!i) {
    ++stats_.param_sets_rejected;
    statustext(mav::MavSeverity::Error, "param: no such parameter ", name);
    return;
  }
  const fc::ParamDef& d = params_->defs()[*i];
  const auto reject = [&](std::string_view why) {
    ++stats_.param_sets_rejected;
    statustext(mav::MavSeverity::Error, name, ": ", why);
    send_param(*i);  // the unchanged value
  };
  if (m.param_type != wire_type(d)) return reject("wrong type");
  if (flight_started_) return reject("not set in flight (read at the start)");
  const float value = d.type == fc::ParamType::Int32
                          ? static_cast<float>(std::bit_cast<std::int32_t>(m.param_value))
                          : m.param_value;
  const float before = params_->value(*i);
  if (const fc::ParamError e = params_->set(name, value); e != fc::ParamError::None) {
    return reject(fc::to_string(e));
  }
  if (config_check_ != nullptr) {
    if (const std::string_view why = config_check_(*params_); !why.empty()) {
      (void)params_->set(name, before);  // back to a configuration that loads
      return reject(why);
    }
  }
  ++stats_.param_sets;
  send_param(*i);
}

// ---- missions ----

void GcsServer::mission_ack(MavMissionResult r, std::uint8_t type) {
  mav::MissionAck a;
  a.target_system = peer_system_;
  a.target_component = peer_component_;
  a.type = static_cast<std::uint8_t>(r);
  a.mission_type = type;
  push(a);
}

fc::MissionConfig GcsServer::mission_config() const {
  if (params_ == nullptr) return {};
  const fc::PositionConfigResult p = fc::position_config(*params_);
  return p.config.mission;  // the defaults if the store does not load (each set is checked)
}

void GcsServer::reject_upload(const GcsMissionCheck& c) {
  uploading_ = false;
  ++stats_.mission_rejects;
  std::array<char, 10> digits{};
  statustext(mav::MavSeverity::Error, "mission item ", decimal(digits, c.index), ": ",
             short_reason(c));
  mission_ack(c.result, kMissionTypeMission);
}

void GcsServer::request_item(std::uint16_t seq) {
  mav::MissionRequestInt r;
  r.seq = seq;
  r.target_system = peer_system_;
  r.target_component = peer_component_;
  r.mission_type = kMissionTypeMission;
  if (push(r)) upload_request_us_ = now_us_;
}

void GcsServer::on_mission_count(const mav::Frame& f) {
  const auto m = read<mav::MissionCount>(f);
  if (!addressed_to_us(m.target_system, m.target_component)) {
    ++stats_.ignored;
    return;
  }
  peer_system_ = f.source.system_id;
  peer_component_ = f.source.component_id;
  uploading_ = false;  // a new count restarts any transfer (QGC after a time-out)
  if (m.mission_type != kMissionTypeMission) {
    // Fences and rally points are not taken over the link (nothing on the board loads one into
    // the flight application's fence); an empty one is what it has.
    mission_ack(m.count == 0 ? MavMissionResult::Accepted : MavMissionResult::Unsupported,
                m.mission_type);
    return;
  }
  if (flight_started_) {
    ++stats_.mission_rejects;
    statustext(mav::MavSeverity::Error, "mission: not replaced in flight");
    mission_ack(MavMissionResult::Denied, m.mission_type);
    return;
  }
  if (m.count > kGcsMissionCapacity) {
    ++stats_.mission_rejects;
    mission_ack(MavMissionResult::NoSpace, m.mission_type);
    return;
  }
  if (m.count == 0) {
    missions_->commit(0);
    ++stats_.mission_uploads;
    mission_ack(MavMissionResult::Accepted, m.mission_type);
    return;
  }
  uploading_ = true;
  upload_count_ = m.count;
  upload_next_ = 0;
  upload_retries_ = 0;
  request_item(0);
}

void GcsServer::on_mission_item(const mav::Frame& f) {
  const auto m = read<mav::MissionItemInt>(f);
  if (!addressed_to_us(m.target_system, m.target_component) || !uploading_ ||
      m.mission_type != kMissionTypeMission) {
    ++stats_.ignored;
    return;
  }
  if (m.seq < upload_next_) {
    // A retransmit (our repeated request crossed the item): already stored. Answering it with
    // another request would make the ground station send the next item twice, and so on.
    ++stats_.mission_repeats;
    return;
  }
  if (m.seq != upload_next_) {
    uploading_ = false;
    ++stats_.mission_rejects;
    mission_ack(MavMissionResult::InvalidSequence, kMissionTypeMission);
    return;
  }
  GcsMissionItem it;
  it.param = {m.param1, m.param2, m.param3, m.param4};
  it.x = m.x;
  it.y = m.y;
  it.z = m.z;
  it.command = m.command;
  it.frame = m.frame;
  it.autocontinue = m.autocontinue;
  // What the item itself says (command, frame, position) is checked as it arrives, about its own
  // position; the mission as a whole once the last item is in.
  LocalProjection at;
  at.set_origin({m.x, m.y, 0});
  fc::MissionItem local;
  if (const MavMissionResult r = to_local(it, at, local); r != MavMissionResult::Accepted) {
    return reject_upload({r, m.seq, fc::MissionError::None});
  }
  const std::span<GcsMissionItem> staged = missions_->staging();
  staged[upload_next_] = it;
  upload_retries_ = 0;
  if (++upload_next_ < upload_count_) {
    request_item(upload_next_);
    return;
  }
  // The whole mission, with the rules a plan is loaded with. Home is not known before the first
  // state: it is taken at the first item with a position, 1 m below the lowest AMSL item (so
  // that no AMSL item is judged below a home not yet known; the flight's start checks again
  // about the real home). Heights between items, which the landing rule reads, do not depend on
  // it.
  LocalProjection home;
  LocalProjection::Fix h{};
  bool have_position = false;
  std::optional<float> lowest_amsl_m;
  for (const GcsMissionItem& s : staged.first(upload_count_)) {
    if (!positional(s.command)) continue;
    if (!have_position) h = {s.x, s.y, 0};
    have_position = true;
    // (A height no aircraft flies, or not a number, is left to the checker: it refuses it.)
    const bool amsl = s.frame == mav::mav_frame::kGlobal || s.frame == mav::mav_frame::kGlobalInt;
    if (amsl && std::isfinite(s.z) && std::fabs(s.z) < 1e5F) {
      lowest_amsl_m = std::min(lowest_amsl_m.value_or(s.z), s.z);
    }
  }
  if (lowest_amsl_m) {
    h.alt_mm = static_cast<std::int32_t>(std::lround((std::floor(*lowest_amsl_m) - 1.0F) * 1e3F));
  }
  home.set_origin(h);
  const GcsMissionCheck c =
      check_uploaded(staged.first(upload_count_), home, mission_config(), missions_->local());
  if (!c.ok()) return reject_upload(c);
  uploading_ = false;
  missions_->commit(upload_count_);
  ++stats_.mission_uploads;
  mission_ack(MavMissionResult::Accepted, kMissionTypeMission);
}

void GcsServer::on_mission_request_list(const mav::Frame& f) {
  const auto m = read<mav::MissionRequestList>(f);
  if (!addressed_to_us(m.target_system, m.target_component)) {
    ++stats_.ignored;
    return;
  }
  peer_system_ = f.source.system_id;
  peer_component_ = f.source.component_id;
  mav::MissionCount c;
  c.count = m.mission_type == kMissionTypeMission
                ? static_cast<std::uint16_t>(missions_->active().size())
                : 0;
  c.target_system = f.source.system_id;
  c.target_component = f.source.component_id;
  c.mission_type = m.mission_type;
  push(c);
}

void GcsServer::on_mission_request(std::uint16_t seq, std::uint8_t type, std::uint8_t sys,
                                   std::uint8_t comp) {
  if (!addressed_to_us(sys, comp)) {
    ++stats_.ignored;
    return;
  }
  const std::span<const GcsMissionItem> items = missions_->active();
  if (type != kMissionTypeMission || seq >= items.size()) {
    mission_ack(MavMissionResult::InvalidSequence, type);
    return;
  }
  const GcsMissionItem& it = items[seq];
  mav::MissionItemInt m;
  m.param1 = it.param[0];
  m.param2 = it.param[1];
  m.param3 = it.param[2];
  m.param4 = it.param[3];
  m.x = it.x;
  m.y = it.y;
  m.z = it.z;
  m.seq = seq;
  m.command = it.command;
  m.target_system = peer_system_;
  m.target_component = peer_component_;
  m.frame = it.frame;
  m.autocontinue = it.autocontinue;
  m.mission_type = kMissionTypeMission;
  if (push(m)) ++stats_.mission_items_sent;
}

void GcsServer::on_mission_clear(const mav::Frame& f) {
  const auto m = read<mav::MissionClearAll>(f);
  if (!addressed_to_us(m.target_system, m.target_component)) {
    ++stats_.ignored;
    return;
  }
  peer_system_ = f.source.system_id;
  peer_component_ = f.source.component_id;
  if (m.mission_type != kMissionTypeMission) {
    mission_ack(MavMissionResult::Accepted, m.mission_type);
    return;
  }
  if (flight_started_) {
    mission_ack(MavMissionResult::Denied, m.mission_type);
    return;
  }
  uploading_ = false;
  missions_->commit(0);
  mission_ack(MavMissionResult::Accepted, m.mission_type);
}

// ---- commands ----

mav::MavResult GcsServer::on_command(const mav::CommandLong& c, mav::FrameEncoder& enc) {
  encoder_ = &enc;
  gcs_seen_ = true;
  switch (c.command) {
    case mav::mav_cmd::kDoSetMode: {
      // param1 base mode (CUSTOM_MODE_ENABLED), param2 PX4 main mode, param3 AUTO's sub mode.
      const auto main = static_cast<std::uint8_t>(c.param[1]);
      const auto sub = static_cast<std::uint8_t>(c.param[2]);
      if ((static_cast<std::uint32_t>(c.param[0]) & mav::mode_flag::kCustomModeEnabled) == 0U) {
        return mav::MavResult::Unsupported;
      }
      if (main == mav::px4_mode::kMainStabilized) {
        mode_request_ = fc::FlightMode::Stabilized;
      } else if (main == mav::px4_mode::kMainAuto && sub == mav::px4_mode::kAutoMission) {
        // PX4: AUTO_MISSION needs a valid mission (condition_auto_mission_available).
        if (mission_refused_) {
          statustext(mav::MavSeverity::Error, "mode: no valid mission");
          return mav::MavResult::Denied;
        }
        mode_request_ = fc::FlightMode::Mission;
      } else if (main == mav::px4_mode::kMainAuto && sub == mav::px4_mode::kAutoLoiter) {
        mode_request_ = fc::FlightMode::Hold;
      } else if (main == mav::px4_mode::kMainAuto && sub == mav::px4_mode::kAutoRtl) {
        mode_request_ = fc::FlightMode::Return;
      } else if (main == mav::px4_mode::kMainAuto && sub == mav::px4_mode::kAutoLand) {
        mode_request_ = fc::FlightMode::Land;  // straight ahead, as the Land failsafe
      } else {
        return mav::MavResult::Unsupported;  // a mode the fixed wing here does not fly
      }
      return mav::MavResult::Accepted;
    }
    case mav::mav_cmd::kComponentArmDisarm: {
      const bool arm = c.param[0] == 1.0F;
      if (!arm && c.param[0] != 0.0F) return mav::MavResult::Denied;
      // PX4 refuses to disarm in the air (unless forced with 21196, which kills the motor).
      constexpr float kForce = 21196.0F;
      if (!arm && !on_ground_ && c.param[1] != kForce) return mav::MavResult::Denied;
      const fc::FlightMode mode = mode_request_.value_or(mode_);
      if (arm && mission_refused_ && mode == fc::FlightMode::Mission) {
        statustext(mav::MavSeverity::Error, "arming denied: no valid mission");
        return mav::MavResult::Denied;
      }
      arm_request_ = arm;
      return mav::MavResult::Accepted;
    }
    default:
      return mav::MavResult::Unsupported;
  }
}

std::optional<fc::FlightMode> GcsServer::take_mode_request() {
  const std::optional<fc::FlightMode> r = mode_request_;
  mode_request_.reset();
  return r;
}
std::optional<bool> GcsServer::take_arm_request() {
  const std::optional<bool> r = arm_request_;
  arm_request_.reset();
  return r;
}

std::uint32_t GcsServer::custom_mode(fc::NavState nav) {
  using namespace mav::px4_mode;  // NOLINT: the mode table reads better unqualified
  switch (nav) {
    case fc::NavState::Stabilized:
      return mav::px4_mode::custom_mode(kMainStabilized);
    case fc::NavState::Mission:
      return mav::px4_mode::custom_mode(kMainAuto, kAutoMission);
    case fc::NavState::Hold:
      return mav::px4_mode::custom_mode(kMainAuto, kAutoLoiter);
    case fc::NavState::Return:
      return mav::px4_mode::custom_mode(kMainAuto, kAutoRtl);
    case fc::NavState::Land:
      return mav::px4_mode::custom_mode(kMainAuto, kAutoLand);
    case fc::NavState::RcRecover:  // PX4 v1.10 reports AUTO_RCRECOVER as AUTO/RTL
      return mav::px4_mode::custom_mode(kMainAuto, kAutoRtl);
    case fc::NavState::DataLinkRecover:
      return mav::px4_mode::custom_mode(kMainAuto, kAutoRtgs);
    case fc::NavState::Termination:  // PX4: TERMINATION -> MANUAL
    case fc::NavState::Lockdown:
    case fc::NavState::NoState:
      break;
  }
  return mav::px4_mode::custom_mode(kMainManual);
}

std::uint8_t GcsServer::base_mode(fc::NavState nav, bool armed) {
  namespace mf = mav::mode_flag;
  std::uint8_t b = mf::kCustomModeEnabled | mf::kHilEnabled;
  if (armed) b |= mf::kSafetyArmed;
  switch (nav) {
    case fc::NavState::Mission:
    case fc::NavState::Hold:
    case fc::NavState::Return:
    case fc::NavState::Land:
    case fc::NavState::RcRecover:
    case fc::NavState::DataLinkRecover:
      b |= mf::kAutoEnabled | mf::kGuidedEnabled | mf::kStabilizeEnabled;
      break;
    case fc::NavState::Stabilized:
      b |= mf::kManualInputEnabled | mf::kStabilizeEnabled;
      break;
    default:
      b |= mf::kManualInputEnabled;
      break;
  }
  return b;
}

// ---- streams ----

void GcsServer::service(const GcsVehicle& v, mav::FrameEncoder& enc) {
  encoder_ = &enc;
  now_us_ = v.time_us;
  if (v.flight_started && !flight_started_ && uploading_) {
    // The flight flies what was committed; uploads are refused from now on.
    uploading_ = false;
    ++stats_.mission_dropped;
    statustext(mav::MavSeverity::Error, "mission: upload unfinished at start, dropped");
  }
  flight_started_ = v.flight_started;
  mode_ = v.mode;
  on_ground_ = v.state == nullptr || v.state->landed;
  if (param_next_ && params_ != nullptr) {
    const std::size_t n = v.flight_started ? kParamsPerService : kParamsPerServiceOnGround;
    for (std::size_t k = 0; k < n && *param_next_ < params_->defs().size(); ++k) {
      send_param((*param_next_)++);
    }
    if (*param_next_ >= params_->defs().size()) param_next_.reset();
  }
  if (uploading_) {
    // A time that went back (the clock changed, board <-> states) counts as "just now".
    if (now_us_ < upload_request_us_) upload_request_us_ = now_us_;
    if (upload_retries_ < kMissionRetries && now_us_ - upload_request_us_ >= kMissionRetryUs) {
      ++upload_retries_;
      request_item(upload_next_);
    }
  }
  if (gcs_seen_) send_telemetry(v);
}

void GcsServer::send_telemetry(const GcsVehicle& v) {
  const std::uint64_t t = v.time_us;
  if (!telemetry_started_ || t + kSysStatusPeriodUs < next_sys_us_) {
    // First call, or a clock that restarted: everything due now.
    telemetry_started_ = true;
    next_sys_us_ = next_att_us_ = next_pos_us_ = next_hud_us_ = t;
  }
  const auto due = [t](std::uint64_t& next, std::uint64_t period) {
    if (t < next) return false;
    next = t - next >= period ? t + period : next + period;
    return true;
  };
  const auto boot_ms = static_cast<std::uint32_t>(t / 1000U);
  if (due(next_sys_us_, kSysStatusPeriodUs)) {
    mav::SysStatus s;
    // MAV_SYS_STATUS_SENSOR: 3D gyro, accel, mag, abs and diff pressure, GPS (the HIL inputs),
    // and rate, attitude, angle control and position control.
    constexpr std::uint32_t kSensors =
        0x1U | 0x2U | 0x4U | 0x8U | 0x10U | 0x20U | 0x400U | 0x800U | 0x1000U | 0x4000U;
    s.onboard_control_sensors_present = kSensors;
    s.onboard_control_sensors_enabled = kSensors;
    s.onboard_control_sensors_health = v.state != nullptr ? kSensors : 0U;
    s.load = v.load_permille;
    s.voltage_battery = 0xFFFF;  // HIL has no battery
    s.current_battery = -1;
    s.errors_comm = v.comm_errors;
    s.battery_remaining = -1;
    if (push(s)) ++stats_.telemetry_sent;
  }
  if (v.state == nullptr) return;
  const fc::VehicleState& st = *v.state;
  if (due(next_att_us_, kAttitudePeriodUs)) {
    mav::Attitude a;
    a.time_boot_ms = boot_ms;
    // ZYX Euler angles of q_nb (roll, pitch, yaw in the aerospace ranges).
    const Eigen::Quaternionf& qq = st.q_nb;
    a.roll = std::atan2(2.0F * (qq.w() * qq.x() + qq.y() * qq.z()),
                        1.0F - 2.0F * (qq.x() * qq.x() + qq.y() * qq.y()));
    a.pitch = std::asin(std::clamp(2.0F * (qq.w() * qq.y() - qq.z() * qq.x()), -1.0F, 1.0F));
    a.yaw = std::atan2(2.0F * (qq.w() * qq.z() + qq.x() * qq.y()),
                       1.0F - 2.0F * (qq.y() * qq.y() + qq.z() * qq.z()));
    a.rollspeed = st.rates_b.x();
    a.pitchspeed = st.rates_b.y();
    a.yawspeed = st.rates_b.z();
    if (push(a)) ++stats_.telemetry_sent;
  }
  // PX4 sends the vehicle's yaw as heading (both messages), not the course over ground.
  const Eigen::Quaternionf& q = st.q_nb;
  const float yaw_rad = std::atan2(2.0F * (q.w() * q.z() + q.x() * q.y()),
                                   1.0F - 2.0F * (q.y() * q.y() + q.z() * q.z()));
  const float heading_deg = std::fmod(yaw_rad * fc::kRadToDeg<float> + 360.0F, 360.0F);
  if (due(next_pos_us_, kPositionPeriodUs)) {
    mav::GlobalPositionInt p;
    p.time_boot_ms = boot_ms;
    p.lat = v.fix.lat_e7;
    p.lon = v.fix.lon_e7;
    p.alt = v.fix.alt_mm;
    p.relative_alt = v.fix.alt_mm - v.home_alt_mm;
    p.vx = cm(st.vel_ned.x());
    p.vy = cm(st.vel_ned.y());
    p.vz = cm(st.vel_ned.z());
    p.hdg = static_cast<std::uint16_t>(std::lround(heading_deg * 100.0F) % 36000);
    if (push(p)) ++stats_.telemetry_sent;
  }
  if (due(next_hud_us_, kHudPeriodUs)) {
    mav::VfrHud h;
    h.airspeed = st.airspeed_ias;
    h.groundspeed = std::hypot(st.vel_ned.x(), st.vel_ned.y());
    h.alt = static_cast<float>(v.fix.alt_mm) * 1e-3F;
    h.climb = -st.vel_ned.z();
    h.heading = static_cast<std::int16_t>(std::lround(heading_deg) % 360);
    h.throttle = static_cast<std::uint16_t>(
        v.armed ? std::lround(std::clamp(v.throttle, 0.0F, 1.0F) * 100.0F) : 0);
    if (push(h)) ++stats_.telemetry_sent;
  }
}

}  // namespace fw
