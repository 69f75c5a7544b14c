// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/control/position_controller.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// Position-control parameters (L1, TECS, take-off, navigator, RTL): PX4 names, v1.10 defaults
/// (fw_pos_control_l1_params.c, navigator/*_params.c, launchdetection_params.c; navigator values
/// are the fixed-wing defaults of rc.fw_defaults), PX4 units and bounds.
/// FW_AIRSPD_MIN/TRIM/MAX live in kAttitudeParams; the loader reads them from the same store.
/// Notes: v1.10's FW_T_HGT_OMEGA is left out: it tunes a height complementary filter that
/// v1.10's TECS no longer has (the height comes from the state), so it would do nothing.
/// FW_TKO_PITCH_MIN is the later PX4 name of the
/// 10 deg that v1.10 hard-codes. RWTO_NAV_ALT (a runway take-off parameter in PX4) is used here
/// as the height below which the wings are held level after a catapult launch.
inline constexpr std::array<ParamDef, 51> kPositionParams{{
    // L1 lateral guidance
    {"FW_L1_PERIOD", ParamType::Float, 20.0F, 1.0F, 50.0F, "s", "L1 period"},
    {"FW_L1_DAMPING", ParamType::Float, 0.75F, 0.6F, 0.9F, "", "L1 damping"},
    {"FW_L1_R_SLEW_MAX", ParamType::Float, 90.0F, 0.0F, 180.0F, "deg/s",
     "L1 roll slew limit (0: off)"},
    {"FW_R_LIM", ParamType::Float, 50.0F, 35.0F, 65.0F, "deg", "Max roll setpoint of guidance"},
    // TECS
    {"FW_T_CLMB_MAX", ParamType::Float, 5.0F, 1.0F, 15.0F, "m/s", "Max climb rate"},
    {"FW_T_SINK_MIN", ParamType::Float, 2.0F, 1.0F, 5.0F, "m/s", "Sink rate at min throttle"},
    {"FW_T_SINK_MAX", ParamType::Float, 5.0F, 2.0F, 15.0F, "m/s", "Max sink rate"},
    {"FW_T_TIME_CONST", ParamType::Float, 5.0F, 1.0F, 10.0F, "s", "TECS pitch time constant"},
    {"FW_T_THRO_CONST", ParamType::Float, 8.0F, 1.0F, 10.0F, "s", "TECS throttle time constant"},
    {"FW_T_THR_DAMP", ParamType::Float, 0.5F, 0.0F, 2.0F, "", "TECS throttle damping"},
    {"FW_T_INTEG_GAIN", ParamType::Float, 0.1F, 0.0F, 2.0F, "", "TECS integrator gain"},
    {"FW_T_VERT_ACC", ParamType::Float, 7.0F, 1.0F, 10.0F, "m/s^2", "Max vertical acceleration"},
    {"FW_T_SPD_OMEGA", ParamType::Float, 2.0F, 1.0F, 10.0F, "rad/s", "Airspeed filter omega"},
    {"FW_T_RLL2THR", ParamType::Float, 15.0F, 0.0F, 20.0F, "", "Bank angle to throttle gain"},
    {"FW_T_SPDWEIGHT", ParamType::Float, 1.0F, 0.0F, 2.0F, "", "Speed vs height weight"},
    {"FW_T_PTCH_DAMP", ParamType::Float, 0.0F, 0.0F, 2.0F, "", "TECS pitch damping"},
    {"FW_T_HRATE_P", ParamType::Float, 0.05F, 0.01F, 1.0F, "1/s", "Height rate P gain"},
    {"FW_T_HRATE_FF", ParamType::Float, 0.8F, 0.0F, 1.0F, "", "Height rate feed-forward"},
    {"FW_T_SRATE_P", ParamType::Float, 0.02F, 0.01F, 1.0F, "1/s", "Speed rate P gain"},
    {"FW_GND_SPD_MIN", ParamType::Float, 5.0F, 0.0F, 40.0F, "m/s",
     "Min ground speed: the airspeed demand rises to keep it towards the waypoint"},
    // throttle and pitch limits
    {"FW_THR_CRUISE", ParamType::Float, 0.6F, 0.0F, 1.0F, "", "Cruise throttle"},
    {"FW_THR_MIN", ParamType::Float, 0.0F, 0.0F, 1.0F, "", "Min throttle"},
    {"FW_THR_MAX", ParamType::Float, 1.0F, 0.0F, 1.0F, "", "Max throttle"},
    {"FW_THR_IDLE", ParamType::Float, 0.15F, 0.0F, 0.4F, "", "Idle throttle (before launch)"},
    {"FW_THR_SLEW_MAX", ParamType::Float, 0.0F, 0.0F, 1.0F, "1/s", "Throttle slew (0: off)"},
    {"FW_P_LIM_MIN", ParamType::Float, -45.0F, -60.0F, 0.0F, "deg", "Min pitch setpoint"},
    {"FW_P_LIM_MAX", ParamType::Float, 45.0F, 0.0F, 60.0F, "deg", "Max pitch setpoint"},
    {"FW_CLMBOUT_DIFF", ParamType::Float, 10.0F, 0.0F, 150.0F, "m", "Climbout altitude difference"},
    {"FW_TKO_PITCH_MIN", ParamType::Float, 10.0F, 0.0F, 45.0F, "deg", "Min pitch in climbout"},
    {"RWTO_NAV_ALT", ParamType::Float, 5.0F, 0.0F, 100.0F, "m", "Wings level below, after launch"},
    // navigator
    {"NAV_ACC_RAD", ParamType::Float, 10.0F, 0.05F, 200.0F, "m", "Waypoint acceptance radius"},
    {"NAV_LOITER_RAD", ParamType::Float, 50.0F, 25.0F, 1000.0F, "m", "Loiter radius"},
    {"NAV_FW_ALT_RAD", ParamType::Float, 10.0F, 0.05F, 200.0F, "m",
     "FW altitude acceptance radius"},
    {"NAV_FW_ALTL_RAD", ParamType::Float, 5.0F, 0.05F, 200.0F, "m",
     "FW altitude acceptance radius of the waypoint before a landing"},
    {"MIS_TAKEOFF_ALT", ParamType::Float, 25.0F, 0.0F, 80.0F, "m", "Minimum take-off altitude"},
    {"RTL_RETURN_ALT", ParamType::Float, 100.0F, 0.0F, 150.0F, "m", "RTL return altitude"},
    {"RTL_DESCEND_ALT", ParamType::Float, 100.0F, 2.0F, 100.0F, "m", "RTL loiter altitude"},
    // landing (FW_LND_FLALT's minimum is 0.5 m, not PX4's 0: the slope geometry divides by it)
    {"FW_LND_ANG", ParamType::Float, 5.0F, 1.0F, 15.0F, "deg", "Landing slope angle"},
    {"FW_LND_HVIRT", ParamType::Float, 10.0F, 1.0F, 15.0F, "m",
     "Flare: virtual height below ground the curve aims at"},
    {"FW_LND_FLALT", ParamType::Float, 3.0F, 0.5F, 25.0F, "m", "Landing flare altitude"},
    {"FW_LND_TLALT", ParamType::Float, -1.0F, -1.0F, 30.0F, "m",
     "Landing throttle limit altitude (< 0: 0.66 FW_LND_FLALT)"},
    {"FW_LND_HHDIST", ParamType::Float, 15.0F, 0.0F, 30.0F, "m",
     "Landing heading hold horizontal distance (0: off)"},
    {"FW_LND_FL_PMIN", ParamType::Float, 2.5F, 0.0F, 15.0F, "deg", "Flare, min pitch"},
    {"FW_LND_FL_PMAX", ParamType::Float, 15.0F, 0.0F, 45.0F, "deg", "Flare, max pitch"},
    {"FW_LND_AIRSPD_SC", ParamType::Float, 1.3F, 1.0F, 1.5F, "",
     "Landing airspeed: this times FW_AIRSPD_MIN"},
    {"FW_THR_LND_MAX", ParamType::Float, 1.0F, 0.0F, 1.0F, "",
     "Throttle limit below the landing throttle limit altitude"},
    // catapult / hand launch
    {"LAUN_ALL_ON", ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "Launch detection on"},
    {"LAUN_CAT_A", ParamType::Float, 30.0F, 0.0F, 100.0F, "m/s^2",
     "Catapult acceleration threshold"},
    {"LAUN_CAT_T", ParamType::Float, 0.05F, 0.0F, 5.0F, "s", "Catapult time threshold"},
    {"LAUN_CAT_MDEL", ParamType::Float, 0.0F, 0.0F, 10.0F, "s", "Motor delay after launch"},
    {"LAUN_CAT_PMAX", ParamType::Float, 30.0F, 0.0F, 45.0F, "deg",
     "Max pitch before full throttle"},
}};
static_assert(param_table_valid(kPositionParams));

enum class PositionConfigError : std::uint8_t {
  None,
  MissingParam,     ///< the store lacks a name of kPositionParams or FW_AIRSPD_MIN/TRIM/MAX
  AirspeedOrder,    ///< not FW_AIRSPD_MIN <= FW_AIRSPD_TRIM <= FW_AIRSPD_MAX with MIN < MAX
  ThrottleOrder,    ///< not FW_THR_MIN <= FW_THR_CRUISE <= FW_THR_MAX with MIN < MAX
  SinkOrder,        ///< FW_T_SINK_MIN > FW_T_SINK_MAX
  RtlOrder,         ///< RTL_DESCEND_ALT > RTL_RETURN_ALT
  FlarePitchOrder,  ///< FW_LND_FL_PMIN > FW_LND_FL_PMAX
};

std::string_view to_string(PositionConfigError e);

struct PositionConfigResult {
  PositionControllerConfig config{};
  PositionConfigError error = PositionConfigError::None;
  std::string_view offending_name{};  ///< the missing parameter, or the first one out of order
  bool ok() const { return error == PositionConfigError::None; }
};

/// Reads kPositionParams and FW_AIRSPD_MIN/TRIM/MAX from a store (PX4 units -> SI, radians).
/// Validate-then-use: on error `config` holds the defaults and `error` says what is wrong.
PositionConfigResult position_config(const ParamStore& store);

}  // namespace fc
