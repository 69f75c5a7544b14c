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

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.onboard_control_sensors_present, m.onboard_control_sensors_enabled,
       m.onboard_control_sensors_health, m.load, m.voltage_battery, m.current_battery,
       m.drop_rate_comm, m.errors_comm, m.errors_count1, m.errors_count2, m.errors_count3,
       m.errors_count4, m.battery_remaining);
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

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.time_boot_ms, m.roll, m.pitch, m.yaw, m.rollspeed, m.pitchspeed, m.yawspeed);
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

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.time_boot_ms, m.lat, m.lon, m.alt, m.relative_alt, m.vx, m.vy, m.vz, m.hdg);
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

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.airspeed, m.groundspeed, m.alt, m.climb, m.heading, m.throttle);
  }
};
static_assert(Message<VfrHud> && encoded_length<VfrHud>() == VfrHud::kLength);

}  // namespace fc::mavlink
