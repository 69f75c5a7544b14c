// SPDX-License-Identifier: MIT
#pragma once
// The budget trace: the exact inputs of fw::FlightApp over one SITL flight, so that the budget
// image in QEMU replays the same flight the host flew. Little-endian, fixed-size fields, encoded
// byte by byte (the same file on the x86-64 host and the Cortex-M7). Layout:
//   header (kHeaderBytes) | params (param_count * kParamBytes) | mission (mission_count *
//   kMissionBytes) | records (record_count * kRecordBytes)
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

#include "firmware/app/sensor_input.hpp"
#include "hal/rc_input.hpp"
#include "shared/core/mission_item.hpp"

namespace fw::trace {

inline constexpr std::array<char, 4> kMagic{'F', 'W', 'B', 'T'};
/// 2: items carry speed, pitch and jumps; 3: records carry the sensor samples (the application
/// estimates onboard), not the vehicle state; 4: and the second IMU's.
inline constexpr std::uint16_t kVersion = 4;
inline constexpr std::size_t kHeaderBytes = 32;
inline constexpr std::size_t kParamNameBytes = 16;  ///< MAVLink param_id length
inline constexpr std::size_t kParamBytes = kParamNameBytes + 4;
/// command, 8 floats (position, radii, loiter time, speed, take-off pitch), jump target and repeat
inline constexpr std::size_t kMissionBytes = 2 + 8 * 4 + 2 * 2;
inline constexpr std::size_t kRcChannels = 8;  ///< channels recorded (the failure switch is 8)
/// The sensor samples of one tick: IMU 0 (time, dt, gyro, accel), IMU 1 (gyro, accel: its time
/// and dt are IMU 0's when the flag says it is present), GPS (time, position, velocity), baro
/// (time, altitude), magnetometer (time, field), pitot (time, TAS, IAS), flags (fresh samples,
/// airspeed valid, landed, IMU 1 present).
inline constexpr std::size_t kSensorBytes =
    (8 + 7 * 4) + 6 * 4 + (8 + 6 * 4) + (8 + 4) + (8 + 3 * 4) + (8 + 2 * 4) + 1;
/// now_us, sensors, rc (time, count, pulses).
inline constexpr std::size_t kRecordBytes = 8 + kSensorBytes + (8 + 1 + kRcChannels * 2);
static_assert(kRecordBytes == 174);
inline constexpr std::size_t kMaxParams = 64;
inline constexpr std::size_t kMaxMission = 64;

struct Header {
  std::uint16_t version = kVersion;
  std::uint16_t param_count = 0;
  std::uint16_t mission_count = 0;
  std::uint32_t record_count = 0;
  std::uint64_t seed = 0;  ///< SITL seed the flight was flown with (for the report)
};

/// One parameter change applied on top of the defaults (name NUL-padded).
struct Param {
  std::array<char, kParamNameBytes> name{};
  float value = 0.0F;
  std::string_view name_view() const {
    return {name.data(),
            static_cast<std::size_t>(std::find(name.begin(), name.end(), '\0') - name.begin())};
  }
};

/// One FlightApp::tick call (the sensor tick).
struct Record {
  std::uint64_t now_us = 0;
  SensorInput sensors{};
  hal::RcFrame rc{};
};

enum class DecodeError : std::uint8_t {
  None,
  BadMagic,
  BadVersion,
  TooManyParams,
  TooManyItems,
  BadCommand
};

constexpr std::string_view to_string(DecodeError e) {
  switch (e) {
    case DecodeError::None:
      return "ok";
    case DecodeError::BadMagic:
      return "not a budget trace (magic is not FWBT)";
    case DecodeError::BadVersion:
      return "unsupported trace version";
    case DecodeError::TooManyParams:
      return "more parameters than kMaxParams";
    case DecodeError::TooManyItems:
      return "more mission items than kMaxMission";
    case DecodeError::BadCommand:
      return "mission item with an unknown command";
  }
  return "?";
}

namespace detail {

class Writer {
 public:
  explicit Writer(std::span<std::uint8_t> out) : out_(out) {}
  void u8(std::uint8_t v) { out_[pos_++] = v; }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void u64(std::uint64_t v) {
    u32(static_cast<std::uint32_t>(v));
    u32(static_cast<std::uint32_t>(v >> 32));
  }
  void f32(float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  std::size_t size() const { return pos_; }

 private:
  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return in_[pos_++]; }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | static_cast<std::uint16_t>(u8()) << 8);
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | static_cast<std::uint32_t>(u16()) << 16;
  }
  std::uint64_t u64() {
    const std::uint64_t lo = u32();
    return lo | static_cast<std::uint64_t>(u32()) << 32;
  }
  float f32() {
    const std::uint32_t bits = u32();
    float v = 0.0F;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
};

inline void vec3(Writer& w, const Eigen::Vector3f& v) {
  w.f32(v.x());
  w.f32(v.y());
  w.f32(v.z());
}
inline Eigen::Vector3f vec3(Reader& r) {
  const float x = r.f32();
  const float y = r.f32();
  return {x, y, r.f32()};
}

}  // namespace detail

inline void encode_header(const Header& h, std::span<std::uint8_t, kHeaderBytes> out) {
  detail::Writer w(out);
  for (char c : kMagic) w.u8(static_cast<std::uint8_t>(c));
  w.u16(h.version);
  w.u16(h.param_count);
  w.u16(h.mission_count);
  w.u16(0);  // reserved
  w.u32(h.record_count);
  w.u64(h.seed);
  while (w.size() < kHeaderBytes) w.u8(0);
}

inline DecodeError decode_header(std::span<const std::uint8_t, kHeaderBytes> in, Header& h) {
  detail::Reader r(in);
  for (char c : kMagic) {
    if (r.u8() != static_cast<std::uint8_t>(c)) return DecodeError::BadMagic;
  }
  h.version = r.u16();
  h.param_count = r.u16();
  h.mission_count = r.u16();
  (void)r.u16();
  h.record_count = r.u32();
  h.seed = r.u64();
  if (h.version != kVersion) return DecodeError::BadVersion;
  if (h.param_count > kMaxParams) return DecodeError::TooManyParams;
  if (h.mission_count > kMaxMission) return DecodeError::TooManyItems;
  return DecodeError::None;
}

inline void encode_param(const Param& p, std::span<std::uint8_t, kParamBytes> out) {
  detail::Writer w(out);
  for (char c : p.name) w.u8(static_cast<std::uint8_t>(c));
  w.f32(p.value);
}

inline Param decode_param(std::span<const std::uint8_t, kParamBytes> in) {
  detail::Reader r(in);
  Param p;
  for (char& c : p.name) c = static_cast<char>(r.u8());
  p.value = r.f32();
  return p;
}

inline void encode_mission_item(const fc::MissionItem& m,
                                std::span<std::uint8_t, kMissionBytes> out) {
  detail::Writer w(out);
  w.u16(static_cast<std::uint16_t>(m.command));
  w.f32(m.north_m);
  w.f32(m.east_m);
  w.f32(m.alt_m);
  w.f32(m.acceptance_radius_m);
  w.f32(m.loiter_radius_m);
  w.f32(m.loiter_time_s);
  w.f32(m.speed_m_s);
  w.f32(m.takeoff_pitch_rad);
  w.u16(m.jump_target);
  w.u16(m.jump_repeat);
}

inline DecodeError decode_mission_item(std::span<const std::uint8_t, kMissionBytes> in,
                                       fc::MissionItem& m) {
  detail::Reader r(in);
  const std::uint16_t cmd = r.u16();
  switch (static_cast<fc::MissionCommand>(cmd)) {
    case fc::MissionCommand::Waypoint:
    case fc::MissionCommand::LoiterUnlimited:
    case fc::MissionCommand::LoiterTime:
    case fc::MissionCommand::ReturnToLaunch:
    case fc::MissionCommand::Land:
    case fc::MissionCommand::Takeoff:
    case fc::MissionCommand::DoJump:
    case fc::MissionCommand::ChangeSpeed:
      break;
    default:
      return DecodeError::BadCommand;
  }
  m.command = static_cast<fc::MissionCommand>(cmd);
  m.north_m = r.f32();
  m.east_m = r.f32();
  m.alt_m = r.f32();
  m.acceptance_radius_m = r.f32();
  m.loiter_radius_m = r.f32();
  m.loiter_time_s = r.f32();
  m.speed_m_s = r.f32();
  m.takeoff_pitch_rad = r.f32();
  m.jump_target = r.u16();
  m.jump_repeat = r.u16();
  return DecodeError::None;
}

namespace detail {

constexpr std::uint8_t kGpsFresh = 1U, kBaroFresh = 2U, kMagFresh = 4U, kAirspeedFresh = 8U,
                       kAirspeedValid = 16U, kLanded = 32U, kImu1 = 64U;

}  // namespace detail

inline void encode_record(const Record& rec, std::span<std::uint8_t, kRecordBytes> out) {
  detail::Writer w(out);
  w.u64(rec.now_us);
  const SensorInput& s = rec.sensors;
  w.u64(s.imu.time_us);
  w.f32(s.imu.dt_s);
  detail::vec3(w, s.imu.gyro_rad_s);
  detail::vec3(w, s.imu.accel_m_s2);
  detail::vec3(w, s.imu1.gyro_rad_s);
  detail::vec3(w, s.imu1.accel_m_s2);
  w.u64(s.gps.time_us);
  detail::vec3(w, s.gps.pos_ned_m);
  detail::vec3(w, s.gps.vel_ned_m_s);
  w.u64(s.baro.time_us);
  w.f32(s.baro.alt_m);
  w.u64(s.mag.time_us);
  detail::vec3(w, s.mag.field_gauss);
  w.u64(s.airspeed.time_us);
  w.f32(s.airspeed.tas_m_s);
  w.f32(s.airspeed_ias_m_s);
  w.u8(static_cast<std::uint8_t>(
      (s.gps_fresh ? detail::kGpsFresh : 0U) | (s.baro_fresh ? detail::kBaroFresh : 0U) |
      (s.mag_fresh ? detail::kMagFresh : 0U) | (s.airspeed_fresh ? detail::kAirspeedFresh : 0U) |
      (s.airspeed_valid ? detail::kAirspeedValid : 0U) | (s.landed ? detail::kLanded : 0U) |
      (s.imu1.time_us != 0 ? detail::kImu1 : 0U)));
  w.u64(rec.rc.time_us);
  w.u8(static_cast<std::uint8_t>(rec.rc.channel_count < kRcChannels ? rec.rc.channel_count
                                                                    : kRcChannels));
  for (std::size_t i = 0; i < kRcChannels; ++i) w.u16(rec.rc.pulse_us[i]);
}

inline Record decode_record(std::span<const std::uint8_t, kRecordBytes> in) {
  detail::Reader r(in);
  Record rec;
  rec.now_us = r.u64();
  SensorInput& s = rec.sensors;
  s.imu.time_us = r.u64();
  s.imu.dt_s = r.f32();
  s.imu.gyro_rad_s = detail::vec3(r);
  s.imu.accel_m_s2 = detail::vec3(r);
  s.imu1.gyro_rad_s = detail::vec3(r);
  s.imu1.accel_m_s2 = detail::vec3(r);
  s.gps.time_us = r.u64();
  s.gps.pos_ned_m = detail::vec3(r);
  s.gps.vel_ned_m_s = detail::vec3(r);
  s.baro.time_us = r.u64();
  s.baro.alt_m = r.f32();
  s.mag.time_us = r.u64();
  s.mag.field_gauss = detail::vec3(r);
  s.airspeed.time_us = r.u64();
  s.airspeed.tas_m_s = r.f32();
  s.airspeed_ias_m_s = r.f32();
  const std::uint8_t flags = r.u8();
  s.gps_fresh = (flags & detail::kGpsFresh) != 0U;
  s.baro_fresh = (flags & detail::kBaroFresh) != 0U;
  s.mag_fresh = (flags & detail::kMagFresh) != 0U;
  s.airspeed_fresh = (flags & detail::kAirspeedFresh) != 0U;
  s.airspeed_valid = (flags & detail::kAirspeedValid) != 0U;
  s.landed = (flags & detail::kLanded) != 0U;
  if ((flags & detail::kImu1) != 0U) {
    s.imu1.time_us = s.imu.time_us;
    s.imu1.dt_s = s.imu.dt_s;
  }
  rec.rc.time_us = r.u64();
  rec.rc.channel_count = r.u8();
  for (std::size_t i = 0; i < kRcChannels; ++i) rec.rc.pulse_us[i] = r.u16();
  return rec;
}

}  // namespace fw::trace
