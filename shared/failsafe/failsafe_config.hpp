// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string_view>

#include "shared/failsafe/auto_recovery.hpp"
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
  AutoRecoveryConfig recovery{};                  ///< NAV_RCL_LT, NAV_DLL_*, NAV_AH_* (action 4)
};

/// A geodetic position in MAVLink units.
struct GeoFix {
  std::int32_t lat_e7 = 0;  ///< degE7
  std::int32_t lon_e7 = 0;  ///< degE7
  std::int32_t alt_mm = 0;  ///< mm above MSL
};

/// The home every simulator here flies from, the HIL link's NED origin (sim::hil's
/// HilEndpointConfig::home): PX4 SITL's Zurich home, at 0 m above MSL.
inline constexpr GeoFix kSimulatorHome{473977418, 85455939, 0};

/// How far from home a recovery point may be (the small-angle projection and the simulated world
/// are local), m.
inline constexpr float kMaxRecoveryDistanceM = 50'000.0F;

/// North/east of `p` from `home`, m: the HIL link's small-angle projection (north = R dlat,
/// east = R cos(lat0) dlon, R = 6371 km), so a point lands where the simulator puts it.
Eigen::Vector2f project_from_home(const GeoFix& home, std::int32_t lat_e7, std::int32_t lon_e7);

/// RC channel the flight application reads throttle from (1-based; AETR, as the simulators send).
inline constexpr std::uint8_t kThrottleChannel = 3;

enum class FailsafeConfigError : std::uint8_t {
  None,
  MissingParam,
  RecoveryPointFar,  ///< NAV_DLL_ACT 4: a point farther than kMaxRecoveryDistanceM from home
  RecoveryPointLow,  ///< NAV_DLL_ACT 4: a point below home's height
};
std::string_view to_string(FailsafeConfigError e);

struct FailsafeConfigResult {
  FailsafeConfig config{};
  FailsafeConfigError error = FailsafeConfigError::None;
  std::string_view param;  ///< the parameter concerned, if any
  constexpr bool ok() const { return error == FailsafeConfigError::None; }
};

/// Reads kFailsafeParams (values already range-checked by the store); times round to whole us.
/// The recovery points (NAV_DLL_CH_*, NAV_AH_*, AMSL) are projected about `home`; with
/// NAV_DLL_ACT 4 the ones it flies must lie within kMaxRecoveryDistanceM of home and not below
/// it (PX4's defaults, at the CASA Outback Challenge's airfield in Queensland, are refused here).
FailsafeConfigResult load_failsafe_config(const ParamStore& params,
                                          const GeoFix& home = kSimulatorHome);

}  // namespace fc
