// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/control/attitude_config.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// Attitude-control parameters: PX4 names, v1.10 defaults (fw_att_control_params.c; FW_AIRSPD_*
/// from fw_pos_control_l1_params.c; TRIM_* from commander), PX4 units and bounds.
/// Bounds: PX4's where they bind the law; FW_R_TC / FW_P_TC are bounded by the law's own acceptance
/// window 0.1 < tc < 3 (PX4's GUI hints 0.4..1 would reject its own HIL airframe's 0.3).
/// Omitted on purpose: wheel controller (FW_W_*), acro (FW_ACRO_*), flaps, battery scaling.
inline constexpr std::array<ParamDef, 32> kAttitudeParams{{
    {"FW_R_TC", ParamType::Float, 0.4F, 0.1F, 2.9F, "s", "Roll angle time constant"},
    {"FW_P_TC", ParamType::Float, 0.4F, 0.1F, 2.9F, "s", "Pitch angle time constant"},
    {"FW_RR_P", ParamType::Float, 0.05F, 0.005F, 1.0F, "%/rad/s", "Roll rate proportional gain"},
    {"FW_RR_I", ParamType::Float, 0.1F, 0.005F, 0.2F, "%/rad", "Roll rate integrator gain"},
    {"FW_RR_FF", ParamType::Float, 0.5F, 0.0F, 10.0F, "%/rad/s", "Roll rate feed-forward"},
    {"FW_RR_IMAX", ParamType::Float, 0.2F, 0.0F, 1.0F, "", "Roll rate integrator limit"},
    {"FW_R_RMAX", ParamType::Float, 70.0F, 0.0F, 90.0F, "deg/s", "Max roll rate setpoint"},
    {"FW_PR_P", ParamType::Float, 0.08F, 0.005F, 1.0F, "%/rad/s", "Pitch rate proportional gain"},
    {"FW_PR_I", ParamType::Float, 0.1F, 0.005F, 0.5F, "%/rad", "Pitch rate integrator gain"},
    {"FW_PR_FF", ParamType::Float, 0.5F, 0.0F, 10.0F, "%/rad/s", "Pitch rate feed-forward"},
    {"FW_PR_IMAX", ParamType::Float, 0.4F, 0.0F, 1.0F, "", "Pitch rate integrator limit"},
    {"FW_P_RMAX_POS", ParamType::Float, 60.0F, 0.0F, 90.0F, "deg/s", "Max pitch-up rate setpoint"},
    {"FW_P_RMAX_NEG", ParamType::Float, 60.0F, 0.0F, 90.0F, "deg/s",
     "Max pitch-down rate setpoint"},
    {"FW_YR_P", ParamType::Float, 0.05F, 0.005F, 1.0F, "%/rad/s", "Yaw rate proportional gain"},
    {"FW_YR_I", ParamType::Float, 0.1F, 0.0F, 50.0F, "%/rad", "Yaw rate integrator gain"},
    {"FW_YR_FF", ParamType::Float, 0.3F, 0.0F, 10.0F, "%/rad/s", "Yaw rate feed-forward"},
    {"FW_YR_IMAX", ParamType::Float, 0.2F, 0.0F, 1.0F, "", "Yaw rate integrator limit"},
    {"FW_Y_RMAX", ParamType::Float, 50.0F, 0.0F, 90.0F, "deg/s", "Max yaw rate setpoint"},
    {"FW_RLL_TO_YAW_FF", ParamType::Float, 0.0F, 0.0F, 10.0F, "",
     "Roll demand to yaw feed-forward"},
    {"TRIM_ROLL", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Roll trim (normalised)"},
    {"TRIM_PITCH", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Pitch trim (normalised)"},
    {"TRIM_YAW", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Yaw trim (normalised)"},
    {"FW_DTRIM_R_VMIN", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Roll trim increment at Vmin"},
    {"FW_DTRIM_R_VMAX", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Roll trim increment at Vmax"},
    {"FW_DTRIM_P_VMIN", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Pitch trim increment at Vmin"},
    {"FW_DTRIM_P_VMAX", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Pitch trim increment at Vmax"},
    {"FW_DTRIM_Y_VMIN", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Yaw trim increment at Vmin"},
    {"FW_DTRIM_Y_VMAX", ParamType::Float, 0.0F, -0.25F, 0.25F, "", "Yaw trim increment at Vmax"},
    {"FW_AIRSPD_MIN", ParamType::Float, 10.0F, 0.5F, 40.0F, "m/s", "Minimum airspeed"},
    {"FW_AIRSPD_TRIM", ParamType::Float, 15.0F, 0.5F, 40.0F, "m/s", "Trim (cruise) airspeed"},
    {"FW_AIRSPD_MAX", ParamType::Float, 20.0F, 0.5F, 40.0F, "m/s", "Maximum airspeed"},
    {"FW_ARSP_MODE", ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "0: use airspeed, 1: ignore it"},
}};
static_assert(param_table_valid(kAttitudeParams));

/// Parameters used by the application's stabilized mode (not by the controller itself).
inline constexpr std::array<ParamDef, 4> kAttitudeModeParams{{
    {"FW_MAN_R_MAX", ParamType::Float, 45.0F, 0.0F, 90.0F, "deg", "Max manual roll"},
    {"FW_MAN_P_MAX", ParamType::Float, 45.0F, 0.0F, 90.0F, "deg", "Max manual pitch"},
    {"FW_RSP_OFF", ParamType::Float, 0.0F, -90.0F, 90.0F, "deg", "Roll setpoint offset"},
    {"FW_PSP_OFF", ParamType::Float, 0.0F, -90.0F, 90.0F, "deg", "Pitch setpoint offset"},
}};
static_assert(param_table_valid(kAttitudeModeParams));

enum class AttitudeConfigError : std::uint8_t {
  None,
  MissingParam,   ///< the store lacks a name of kAttitudeParams/kAttitudeModeParams
  AirspeedOrder,  ///< not FW_AIRSPD_MIN <= FW_AIRSPD_TRIM <= FW_AIRSPD_MAX with MIN < MAX
};

std::string_view to_string(AttitudeConfigError e);

struct AttitudeConfigResult {
  AttitudeConfig config{};
  AttitudeConfigError error = AttitudeConfigError::None;
  std::string_view offending_name{};  ///< the missing parameter, or the airspeed one out of order
};

/// Reads kAttitudeParams and kAttitudeModeParams from a store (PX4 units -> SI/radians).
/// Validate-then-use: on error `config` holds the defaults and `error` says what is wrong.
AttitudeConfigResult attitude_config(const ParamStore& store);

}  // namespace fc
