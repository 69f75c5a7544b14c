// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc::mavlink {

// The few common.xml enum values the HIL link uses (names as in common.xml, values checked there).

enum class MavType : std::uint8_t { Generic = 0, FixedWing = 1, Gcs = 6 };
enum class MavAutopilot : std::uint8_t { Generic = 0, Px4 = 12, Invalid = 8 };
enum class MavState : std::uint8_t {
  Uninit = 0,
  Boot = 1,
  Calibrating = 2,
  Standby = 3,
  Active = 4,
  Critical = 5,
  Emergency = 6,
  Poweroff = 7
};

/// MAV_MODE_FLAG bits of HEARTBEAT.base_mode and HIL_ACTUATOR_CONTROLS.mode.
namespace mode_flag {
inline constexpr std::uint8_t kCustomModeEnabled = 1;
inline constexpr std::uint8_t kTestEnabled = 2;
inline constexpr std::uint8_t kAutoEnabled = 4;
inline constexpr std::uint8_t kGuidedEnabled = 8;
inline constexpr std::uint8_t kStabilizeEnabled = 16;
inline constexpr std::uint8_t kHilEnabled = 32;
inline constexpr std::uint8_t kManualInputEnabled = 64;
inline constexpr std::uint8_t kSafetyArmed = 128;
}  // namespace mode_flag

enum class MavResult : std::uint8_t {
  Accepted = 0,
  TemporarilyRejected = 1,
  Denied = 2,
  Unsupported = 3,
  Failed = 4,
  InProgress = 5
};

enum class MavSeverity : std::uint8_t {
  Emergency = 0,
  Alert = 1,
  Critical = 2,
  Error = 3,
  Warning = 4,
  Notice = 5,
  Info = 6,
  Debug = 7
};

/// MAV_CMD values used over COMMAND_LONG.
namespace mav_cmd {
inline constexpr std::uint16_t kSetMessageInterval = 511;
inline constexpr std::uint16_t kComponentArmDisarm = 400;
}  // namespace mav_cmd

/// HIL_SENSOR.fields_updated: bits 0..12 = acc xyz, gyro xyz, mag xyz, abs, diff, alt, temperature.
inline constexpr std::uint32_t kHilSensorAllFields = 0x1FFF;

}  // namespace fc::mavlink
