// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/failsafe/failsafe_types.hpp"
#include "shared/params/param_def.hpp"

namespace fc {

inline constexpr float kLinkLossActionMaxF = static_cast<float>(kLinkLossActionMax);

/// Link-loss failsafes with PX4 v1.10's names, defaults and bounds (commander_params.c,
/// navigator_params.c, rc_params.c), plus FW_FS_STATE_T, ours: PX4 has no time-out for a
/// missing estimate because its estimator runs on the board; a HIL or SITL state can stop.
inline constexpr std::array<ParamDef, 7> kFailsafeParams{{
    {"COM_RC_LOSS_T", ParamType::Float, 0.5F, 0.0F, 35.0F, "s",
     "RC loss time-out: no usable RC frame for this long is RC loss"},
    {"COM_DL_LOSS_T", ParamType::Int32, 10.0F, 5.0F, 300.0F, "s",
     "Data-link loss time-out: no GCS HEARTBEAT for this long (after a first one)"},
    {"NAV_RCL_ACT", ParamType::Int32, 2.0F, 0.0F, kLinkLossActionMaxF, "",
     "RC loss action: 0 off, 1 hold, 2 return, 3 land, 5 terminate, 6 lockdown (4 not flown)"},
    {"NAV_DLL_ACT", ParamType::Int32, 0.0F, 0.0F, kLinkLossActionMaxF, "",
     "Data-link loss action: 0 off, 1 hold, 2 return, 3 land, 5 terminate, 6 lockdown (4 not "
     "flown)"},
    {"RC_FAILS_THR", ParamType::Int32, 0.0F, 0.0F, 2200.0F, "us",
     "RC failsafe value: a frame with the failsafe channel below this is no frame (0 = off)"},
    {"RC_MAP_FAILSAFE", ParamType::Int32, 0.0F, 0.0F, 18.0F, "",
     "RC failsafe channel (1-based); 0 = the throttle channel (3)"},
    {"FW_FS_STATE_T", ParamType::Float, 0.5F, 0.02F, 5.0F, "s",
     "No finite, advancing vehicle state for this long: outputs to their safe values"},
}};
static_assert(param_table_valid(kFailsafeParams));

}  // namespace fc
