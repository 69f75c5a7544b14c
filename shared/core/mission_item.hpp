// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

/// Mission item kinds, numbered as MAVLink's MAV_CMD_NAV_* (and so as QGroundControl .plan files).
enum class MissionCommand : std::uint16_t {
  Waypoint = 16,         ///< MAV_CMD_NAV_WAYPOINT
  LoiterUnlimited = 17,  ///< MAV_CMD_NAV_LOITER_UNLIM
  LoiterTime = 19,       ///< MAV_CMD_NAV_LOITER_TIME
  ReturnToLaunch = 20,   ///< MAV_CMD_NAV_RETURN_TO_LAUNCH
  Land = 21,             ///< MAV_CMD_NAV_LAND
  Takeoff = 22,          ///< MAV_CMD_NAV_TAKEOFF
  DoJump = 177,          ///< MAV_CMD_DO_JUMP: no position, goes to jump_target repeat times
  ChangeSpeed = 178,     ///< MAV_CMD_DO_CHANGE_SPEED: no position, done when reached
};

/// An item the aircraft flies to (not a DO_* item, which has no position and is done as soon as
/// it is reached).
constexpr bool is_flown(MissionCommand c) {
  return c != MissionCommand::DoJump && c != MissionCommand::ChangeSpeed;
}

/// One mission item in the local frame of home (plans in lat/lon are projected by the host tools).
struct MissionItem {
  MissionCommand command = MissionCommand::Waypoint;
  float north_m = 0.0F;              ///< from home, m
  float east_m = 0.0F;               ///< from home, m
  float alt_m = 0.0F;                ///< above home, m (positive up)
  float acceptance_radius_m = 0.0F;  ///< 0 = NAV_ACC_RAD
  float loiter_radius_m = 0.0F;      ///< 0 = NAV_LOITER_RAD; negative = counter-clockwise
  float loiter_time_s = 0.0F;        ///< LoiterTime only
  float speed_m_s = -1.0F;           ///< ChangeSpeed only: airspeed setpoint, m/s (<= 0: no change)
  /// Takeoff only: climbout minimum pitch, rad (MAVLink param 1 in degrees; PX4 flies at least
  /// max(this, 10 deg) while more than FW_CLMBOUT_DIFF below the take-off height).
  float takeoff_pitch_rad = 0.0F;
  std::uint16_t jump_target = 0;  ///< DoJump only: index of the item jumped to (MAVLink seq)
  std::uint16_t jump_repeat = 0;  ///< DoJump only: how many times the jump is taken
};

}  // namespace fc
