// SPDX-License-Identifier: MIT
#pragma once
// What a ground station shows (PX4 v1.10 streams these to QGroundControl).
#include <array>
#include <cstddef>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// SYS_STATUS (#1): sensors, load, battery (MAVLink 1 fields; the extended masks are not sent).
struct SysStatus {
  static constexpr std::uint32_t kId = 1;
  static constexpr std::uint8_t kCrcExtra = 124;
  static constexpr std::size_t kBaseLength = 31;
  static constexpr std::size_t kLength = 31;

  std::uint32_t onboard_control_sensors_present = 0;  ///< MAV_SYS_STATUS_SENSOR bits
  std::uint32_t onboard_control_sensors_enabled = 0;
  std::uint32_t onboard_control_sensors_health = 0;
  std::uint16_t load = 0;             ///< per mille of the main loop
  std::uint16_t voltage_battery = 0;  ///< mV; UINT16_MAX unknown
  std::int16_t current_battery = 0;   ///< cA; -1 unknown
  std::uint16_t drop_rate_comm = 0;   ///< c%
  std::uint16_t errors_comm = 0;      ///< parser errors
  std::uint16_t errors_count1 = 0;
  std::uint16_t errors_count2 = 0;
  std::uint16_t errors_count3 = 0;
  std::uint16_t errors_count4 = 0;
  std::int8_t battery_remaining = 0;  ///< %; -1 unknown

  constexpr void encode(PayloadWriter& w) const {
    w.u32(onboard_control_sensors_present);
    w.u32(onboard_control_sensors_enabled);
    w.u32(onboard_control_sensors_health);
    w.u16(load);
    w.u16(voltage_battery);
    w.i16(current_battery);
    w.u16(drop_rate_comm);
    w.u16(errors_comm);
    w.u16(errors_count1);
    w.u16(errors_count2);
    w.u16(errors_count3);
    w.u16(errors_count4);
    w.i8(battery_remaining);
  }
  static constexpr SysStatus decode(PayloadReader& r) {
    SysStatus m;
    m.onboard_control_sensors_present = r.u32();
    m.onboard_control_sensors_enabled = r.u32();
    m.onboard_control_sensors_health = r.u32();
    m.load = r.u16();
    m.voltage_battery = r.u16();
    m.current_battery = r.i16();
    m.drop_rate_comm = r.u16();
    m.errors_comm = r.u16();
    m.errors_count1 = r.u16();
    m.errors_count2 = r.u16();
    m.errors_count3 = r.u16();
    m.errors_count4 = r.u16();
    m.battery_remaining = r.i8();
    return m;
  }
};
static_assert(Message<SysStatus> && encoded_length<SysStatus>() == SysStatus::kLength);

/// ATTITUDE (#30): Euler angles rad and body rates rad/s, FRD / NED.
struct Attitude {
  static constexpr std::uint32_t kId = 30;
  static constexpr std::uint8_t kCrcExtra = 39;
  static constexpr std::size_t kBaseLength = 28;
  static constexpr std::size_t kLength = 28;

  std::uint32_t time_boot_ms = 0;
  float roll = 0;
  float pitch = 0;
  float yaw = 0;
  float rollspeed = 0;
  float pitchspeed = 0;
  float yawspeed = 0;

  constexpr void encode(PayloadWriter& w) const {
    w.u32(time_boot_ms);
    w.f32(roll);
    w.f32(pitch);
    w.f32(yaw);
    w.f32(rollspeed);
    w.f32(pitchspeed);
    w.f32(yawspeed);
  }
  static constexpr Attitude decode(PayloadReader& r) {
    Attitude m;
    m.time_boot_ms = r.u32();
    m.roll = r.f32();
    m.pitch = r.f32();
    m.yaw = r.f32();
    m.rollspeed = r.f32();
    m.pitchspeed = r.f32();
    m.yawspeed = r.f32();
    return m;
  }
};
static_assert(Message<Attitude> && encoded_length<Attitude>() == Attitude::kLength);

/// GLOBAL_POSITION_INT (#33): degE7, alt mm AMSL, relative_alt mm above home, cm/s NED.
struct GlobalPositionInt {
  static constexpr std::uint32_t kId = 33;
  static constexpr std::uint8_t kCrcExtra = 104;
  static constexpr std::size_t kBaseLength = 28;
  static constexpr std::size_t kLength = 28;

  std::uint32_t time_boot_ms = 0;
  std::int32_t lat = 0;
  std::int32_t lon = 0;
  std::int32_t alt = 0;
  std::int32_t relative_alt = 0;
  std::int16_t vx = 0;
  std::int16_t vy = 0;
  std::int16_t vz = 0;
  std::uint16_t hdg = 0;  ///< cdeg; UINT16_MAX unknown

  constexpr void encode(PayloadWriter& w) const {
    w.u32(time_boot_ms);
    w.i32(lat);
    w.i32(lon);
    w.i32(alt);
    w.i32(relative_alt);
    w.i16(vx);
    w.i16(vy);
    w.i16(vz);
    w.u16(hdg);
  }
  static constexpr GlobalPositionInt decode(PayloadReader& r) {
    GlobalPositionInt m;
    m.time_boot_ms = r.u32();
    m.lat = r.i32();
    m.lon = r.i32();
    m.alt = r.i32();
    m.relative_alt = r.i32();
    m.vx = r.i16();
    m.vy = r.i16();
    m.vz = r.i16();
    m.hdg = r.u16();
    return m;
  }
};
static_assert(Message<GlobalPositionInt> &&
              encoded_length<GlobalPositionInt>() == GlobalPositionInt::kLength);

/// VFR_HUD (#74): airspeed and groundspeed m/s, alt m AMSL, climb m/s, heading deg, throttle %.
struct VfrHud {
  static constexpr std::uint32_t kId = 74;
  static constexpr std::uint8_t kCrcExtra = 20;
  static constexpr std::size_t kBaseLength = 20;
  static constexpr std::size_t kLength = 20;

  float airspeed = 0;
  float groundspeed = 0;
  float alt = 0;
  float climb = 0;
  std::int16_t heading = 0;
  std::uint16_t throttle = 0;

  constexpr void encode(PayloadWriter& w) const {
    w.f32(airspeed);
    w.f32(groundspeed);
    w.f32(alt);
    w.f32(climb);
    w.i16(heading);
    w.u16(throttle);
  }
  static constexpr VfrHud decode(PayloadReader& r) {
    VfrHud m;
    m.airspeed = r.f32();
    m.groundspeed = r.f32();
    m.alt = r.f32();
    m.climb = r.f32();
    m.heading = r.i16();
    m.throttle = r.u16();
    return m;
  }
};
static_assert(Message<VfrHud> && encoded_length<VfrHud>() == VfrHud::kLength);

}  // namespace fc::mavlink
