// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/failsafe/failsafe_types.hpp"
#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// vehicle_status (PX4 v1.10 names and types, the fields the testbed has): what flies and why, so
/// Flight Review shades its plots by flight mode. The one-byte fields are not in the .msg's order
/// (v1.10 declares nav_state before arming_state); readers look fields up by name.
struct VehicleStatus {
  static constexpr std::string_view kName = "vehicle_status";
  static constexpr std::string_view kFormat =
      "vehicle_status:uint64_t timestamp;uint8_t arming_state;uint8_t nav_state;bool failsafe;"
      "uint8_t vehicle_type;bool is_vtol;bool rc_signal_lost;bool data_link_lost;";
  static constexpr std::size_t kSize = 15;

  /// vehicle_status.msg constants used here.
  static constexpr std::uint8_t kArmingStateArmed = 2;
  static constexpr std::uint8_t kVehicleTypeFixedWing = 2;
  static constexpr std::uint8_t kNavAutoMission = 3;
  static constexpr std::uint8_t kNavAutoLoiter = 4;
  static constexpr std::uint8_t kNavAutoRtl = 5;
  static constexpr std::uint8_t kNavAutoRcRecover = 6;
  static constexpr std::uint8_t kNavAutoRtgs = 7;
  static constexpr std::uint8_t kNavTermination = 13;
  static constexpr std::uint8_t kNavStab = 15;
  static constexpr std::uint8_t kNavAutoLand = 18;

  std::uint64_t timestamp = 0;  ///< us
  std::uint8_t arming_state = kArmingStateArmed;
  std::uint8_t nav_state = kNavAutoMission;  ///< NAVIGATION_STATE_*, see px4_nav_state()
  bool failsafe = false;                     ///< a failsafe decides what flies
  std::uint8_t vehicle_type = kVehicleTypeFixedWing;
  bool is_vtol = false;
  bool rc_signal_lost = false;
  bool data_link_lost = false;

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp)
        .u8(arming_state)
        .u8(nav_state)
        .boolean(failsafe)
        .u8(vehicle_type)
        .boolean(is_vtol)
        .boolean(rc_signal_lost)
        .boolean(data_link_lost);
  }
};
static_assert(topic_consistent<VehicleStatus>());

/// PX4 v1.10's nav_state for what the testbed flies. Lockdown and "no state" have no navigation
/// state of their own in PX4 (lockdown is an actuator flag there); both, like termination, fly
/// nothing with safe outputs, so they are logged as TERMINATION.
constexpr std::uint8_t px4_nav_state(NavState s) {
  switch (s) {
    case NavState::Stabilized:
      return VehicleStatus::kNavStab;
    case NavState::Mission:
      return VehicleStatus::kNavAutoMission;
    case NavState::Hold:
      return VehicleStatus::kNavAutoLoiter;
    case NavState::Return:
      return VehicleStatus::kNavAutoRtl;
    case NavState::Land:
      return VehicleStatus::kNavAutoLand;
    case NavState::RcRecover:
      return VehicleStatus::kNavAutoRcRecover;
    case NavState::DataLinkRecover:
      return VehicleStatus::kNavAutoRtgs;
    case NavState::Termination:
    case NavState::Lockdown:
    case NavState::NoState:
      return VehicleStatus::kNavTermination;
  }
  return VehicleStatus::kNavTermination;
}

}  // namespace fc::ulog
