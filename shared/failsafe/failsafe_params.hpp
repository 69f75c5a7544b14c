// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/failsafe/failsafe_types.hpp"
#include "shared/params/param_def.hpp"

namespace fc {

inline constexpr float kLinkLossActionMaxF = static_cast<float>(kLinkLossActionMax);

/// Link-loss failsafes with PX4 v1.10's names, defaults and bounds (commander_params.c,
/// navigator_params.c, rc_params.c, rcloss_params.c, datalinkloss_params.c), plus FW_FS_STATE_T,
/// ours: PX4 has no time-out for a missing estimate because its estimator runs on the board; a
/// HIL or SITL state can stop. Where v1.10 gives no upper bound (NAV_RCL_LT, NAV_AH_ALT) the
/// bound is the neighbouring parameter's (3600 s, 30000 m). The degE7 coordinates are stored as
/// float like every parameter here: exact to 16-128 degE7 (2 cm to 1.4 m), so the CASA defaults
/// read back 8 and 2 degE7 off (-266072128, 1518453888).
inline constexpr std::array<ParamDef, 18> kFailsafeParams{{
    {"COM_RC_LOSS_T", ParamType::Float, 0.5F, 0.0F, 35.0F, "s",
     "RC loss time-out: no usable RC frame for this long is RC loss"},
    {"COM_DL_LOSS_T", ParamType::Int32, 10.0F, 5.0F, 300.0F, "s",
     "Data-link loss time-out: no GCS HEARTBEAT for this long (after a first one)"},
    {"NAV_RCL_ACT", ParamType::Int32, 2.0F, 0.0F, kLinkLossActionMaxF, "",
     "RC loss action: 0 off, 1 hold, 2 return, 3 land, 4 auto-recovery (loiter NAV_RCL_LT, then "
     "terminate), 5 terminate, 6 lockdown"},
    {"NAV_DLL_ACT", ParamType::Int32, 0.0F, 0.0F, kLinkLossActionMaxF, "",
     "Data-link loss action: 0 off, 1 hold, 2 return, 3 land, 4 auto-recovery (comms hold, "
     "airfield home, terminate), 5 terminate, 6 lockdown"},
    {"RC_FAILS_THR", ParamType::Int32, 0.0F, 0.0F, 2200.0F, "us",
     "RC failsafe value: a frame with the failsafe channel below this is no frame (0 = off)"},
    {"RC_MAP_FAILSAFE", ParamType::Int32, 0.0F, 0.0F, 18.0F, "",
     "RC failsafe channel (1-based); 0 = the throttle channel (3)"},
    {"FW_FS_STATE_T", ParamType::Float, 0.5F, 0.02F, 5.0F, "s",
     "No finite, advancing vehicle state for this long: outputs to their safe values"},
    {"NAV_RCL_LT", ParamType::Float, 120.0F, -1.0F, 3600.0F, "s",
     "RC loss auto-recovery (NAV_RCL_ACT 4): loiter this long where RC was lost, then terminate "
     "(<= 0: terminate at once)"},
    {"NAV_DLL_CH_T", ParamType::Float, 120.0F, 0.0F, 3600.0F, "s",
     "Data-link auto-recovery: wait at the comms-hold point this long"},
    {"NAV_DLL_CH_LAT", ParamType::Int32, -266072120.0F, -900000000.0F, 900000000.0F, "deg*1e7",
     "Data-link auto-recovery: comms-hold point latitude"},
    {"NAV_DLL_CH_LON", ParamType::Int32, 1518453890.0F, -1800000000.0F, 1800000000.0F, "deg*1e7",
     "Data-link auto-recovery: comms-hold point longitude"},
    {"NAV_DLL_CH_ALT", ParamType::Float, 600.0F, -50.0F, 30000.0F, "m",
     "Data-link auto-recovery: comms-hold point altitude (AMSL)"},
    {"NAV_DLL_AH_T", ParamType::Float, 120.0F, 0.0F, 3600.0F, "s",
     "Data-link auto-recovery: wait at the airfield home point this long, then terminate"},
    {"NAV_DLL_N", ParamType::Int32, 2.0F, 0.0F, 1000.0F, "",
     "Data-link auto-recovery: after more losses than this, fly to airfield home directly"},
    {"NAV_DLL_CHSK", ParamType::Int32, 0.0F, 0.0F, 1.0F, "",
     "Data-link auto-recovery: 1 = skip the comms-hold point"},
    {"NAV_AH_LAT", ParamType::Int32, -265847810.0F, -900000000.0F, 900000000.0F, "deg*1e7",
     "Data-link auto-recovery: airfield home latitude"},
    {"NAV_AH_LON", ParamType::Int32, 1518423250.0F, -1800000000.0F, 1800000000.0F, "deg*1e7",
     "Data-link auto-recovery: airfield home longitude"},
    {"NAV_AH_ALT", ParamType::Float, 600.0F, -50.0F, 30000.0F, "m",
     "Data-link auto-recovery: airfield home altitude (AMSL)"},
}};
static_assert(param_table_valid(kFailsafeParams));

}  // namespace fc
