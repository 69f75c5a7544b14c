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
inline constexpr std::uint16_t kDoSetMode = 176;  ///< p1 base mode, p2 custom main, p3 sub
inline constexpr std::uint16_t kPreflightRebootShutdown = 246;
inline constexpr std::uint16_t kComponentArmDisarm = 400;  ///< p1 1 arm / 0 disarm
inline constexpr std::uint16_t kSetMessageInterval = 511;
}  // namespace mav_cmd

/// MAV_PARAM_TYPE values PX4 uses.
enum class MavParamType : std::uint8_t { Int32 = 6, Real32 = 9 };

/// MAV_MISSION_RESULT (MISSION_ACK.type).
enum class MavMissionResult : std::uint8_t {
  Accepted = 0,
  Error = 1,
  UnsupportedFrame = 2,
  Unsupported = 3,
  NoSpace = 4,
  Invalid = 5,
  InvalidParam1 = 6,
  InvalidParam2 = 7,
  InvalidParam3 = 8,
  InvalidParam4 = 9,
  InvalidParam5X = 10,
  InvalidParam6Y = 11,
  InvalidParam7 = 12,
  InvalidSequence = 13,
  Denied = 14,
  OperationCancelled = 15,
};

/// MAV_MISSION_TYPE.
enum class MavMissionType : std::uint8_t { Mission = 0, Fence = 1, Rally = 2, All = 255 };

/// MAV_FRAME values of mission items.
namespace mav_frame {
inline constexpr std::uint8_t kGlobal = 0;             ///< AMSL
inline constexpr std::uint8_t kMission = 2;            ///< no position (DO_ items, RTL)
inline constexpr std::uint8_t kGlobalRelativeAlt = 3;  ///< above home
inline constexpr std::uint8_t kGlobalInt = 5;
inline constexpr std::uint8_t kGlobalRelativeAltInt = 6;
inline constexpr std::uint8_t kGlobalTerrainAlt = 10;
inline constexpr std::uint8_t kGlobalTerrainAltInt = 11;
}  // namespace mav_frame

/// PX4's custom_mode of HEARTBEAT (px4_custom_mode.h): main mode in bits 16-23, sub mode 24-31.
namespace px4_mode {
inline constexpr std::uint8_t kMainManual = 1;
inline constexpr std::uint8_t kMainAuto = 4;
inline constexpr std::uint8_t kMainStabilized = 7;
inline constexpr std::uint8_t kAutoLoiter = 3;
inline constexpr std::uint8_t kAutoMission = 4;
inline constexpr std::uint8_t kAutoRtl = 5;
inline constexpr std::uint8_t kAutoLand = 6;
inline constexpr std::uint8_t kAutoRtgs = 7;
constexpr std::uint32_t custom_mode(std::uint8_t main, std::uint8_t sub = 0) {
  return (static_cast<std::uint32_t>(main) << 16U) | (static_cast<std::uint32_t>(sub) << 24U);
}
static_assert(custom_mode(kMainAuto, kAutoMission) == 0x04040000U);
}  // namespace px4_mode

/// HIL_SENSOR.fields_updated: bits 0..12 = acc xyz, gyro xyz, mag xyz, abs, diff, alt, temperature.
inline constexpr std::uint32_t kHilSensorAllFields = 0x1FFF;

}  // namespace fc::mavlink
