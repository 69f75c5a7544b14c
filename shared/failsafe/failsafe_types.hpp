// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string_view>

namespace fc {

/// What NAV_RCL_ACT and NAV_DLL_ACT ask for, numbered as PX4 v1.10 (link_loss_actions_t).
enum class LinkLossAction : std::uint8_t {
  Disabled = 0,
  Hold = 1,         ///< loiter where the loss happened (AUTO_LOITER)
  Return = 2,       ///< return to launch; the mode becomes Return (PX4 switches main_state)
  Land = 3,         ///< land straight ahead where the loss happened (AUTO_LAND)
  AutoRecover = 4,  ///< CASA Outback rules: timed loiters, then termination (AutoRecovery)
  Terminate = 5,    ///< flight termination: outputs to their safe values, latched
  Lockdown = 6,     ///< outputs to their safe values while the loss lasts
};
inline constexpr std::uint8_t kLinkLossActionMax = 6;

/// The mode the pilot or the ground station chose (PX4's main_state, the subset flown here).
enum class FlightMode : std::uint8_t {
  Stabilized = 0,  ///< sticks -> roll/pitch angles and throttle (PX4 STAB)
  Mission = 1,     ///< AUTO_MISSION
  Hold = 2,        ///< AUTO_LOITER
  Return = 3,      ///< AUTO_RTL
  Land = 4,        ///< AUTO_LAND: the fixed-wing landing straight ahead (as the Land failsafe)
};

/// What actually flies this tick (PX4's nav_state): the mode, or the failsafe's override.
enum class NavState : std::uint8_t {
  Stabilized = 0,
  Mission = 1,
  Hold = 2,
  Return = 3,
  Termination = 4,  ///< latched until the application restarts
  Lockdown = 5,
  NoState = 6,          ///< no usable vehicle state: nothing can be flown, outputs safe
  Land = 7,             ///< AUTO_LAND: the fixed-wing landing, straight ahead on the flat ground
  RcRecover = 8,        ///< AUTO_RCRECOVER: RC loss auto-recovery (loiter, then terminate)
  DataLinkRecover = 9,  ///< AUTO_RTGS: data-link loss auto-recovery (comms hold, airfield home)
};

/// Why the failsafe acts; a bit set (several losses can overlap).
namespace failsafe_cause {
inline constexpr std::uint8_t kRcLoss = 1U << 0U;
inline constexpr std::uint8_t kDataLinkLoss = 1U << 1U;
inline constexpr std::uint8_t kStateLoss = 1U << 2U;
}  // namespace failsafe_cause

/// One change of the failsafe's causes or nav state, for the logs.
struct FailsafeEvent {
  std::uint64_t time_us = 0;
  std::uint8_t causes_before = 0;  ///< failsafe_cause bits
  std::uint8_t causes_after = 0;
  NavState from = NavState::Mission;
  NavState to = NavState::Mission;
};

constexpr std::string_view to_string(NavState s) {
  switch (s) {
    case NavState::Stabilized:
      return "stabilized";
    case NavState::Mission:
      return "mission";
    case NavState::Hold:
      return "hold";
    case NavState::Return:
      return "return";
    case NavState::Termination:
      return "termination";
    case NavState::Lockdown:
      return "lockdown";
    case NavState::NoState:
      return "no-state";
    case NavState::Land:
      return "land";
    case NavState::RcRecover:
      return "rc-recover";
    case NavState::DataLinkRecover:
      return "datalink-recover";
  }
  return "?";
}

/// True for the auto-recovery nav states (their position setpoints come from AutoRecovery).
constexpr bool auto_recovery(NavState s) {
  return s == NavState::RcRecover || s == NavState::DataLinkRecover;
}

/// True when the outputs must be at their safe values (throttle off, surfaces centred).
constexpr bool safe_outputs(NavState s) {
  return s == NavState::Termination || s == NavState::Lockdown || s == NavState::NoState;
}

}  // namespace fc
