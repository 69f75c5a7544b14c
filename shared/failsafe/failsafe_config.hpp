// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string_view>

#include "shared/failsafe/failsafe_types.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// The failsafe's settings in integers (kFailsafeParams gives names, units and bounds).
struct FailsafeConfig {
  std::uint32_t rc_loss_timeout_us = 500'000;                ///< COM_RC_LOSS_T
  std::uint32_t dl_loss_timeout_us = 10'000'000;             ///< COM_DL_LOSS_T
  LinkLossAction rc_loss_action = LinkLossAction::Return;    ///< NAV_RCL_ACT
  LinkLossAction dl_loss_action = LinkLossAction::Disabled;  ///< NAV_DLL_ACT
  std::uint16_t rc_fails_thr_us = 0;                         ///< RC_FAILS_THR, 0 = off
  std::uint8_t rc_fails_channel = 3;  ///< 1-based; RC_MAP_FAILSAFE, 0 -> throttle (channel 3)
  std::uint32_t state_loss_timeout_us = 500'000;  ///< FW_FS_STATE_T
};

/// RC channel the flight application reads throttle from (1-based; AETR, as the simulators send).
inline constexpr std::uint8_t kThrottleChannel = 3;

enum class FailsafeConfigError : std::uint8_t { None, MissingParam, ActionNotFlown };
std::string_view to_string(FailsafeConfigError e);

struct FailsafeConfigResult {
  FailsafeConfig config{};
  FailsafeConfigError error = FailsafeConfigError::None;
  std::string_view param;  ///< the parameter concerned, if any
  constexpr bool ok() const { return error == FailsafeConfigError::None; }
};

/// Reads kFailsafeParams (values already range-checked by the store); times round to whole us.
FailsafeConfigResult load_failsafe_config(const ParamStore& params);

}  // namespace fc
