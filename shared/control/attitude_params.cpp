// SPDX-License-Identifier: MIT
#include "shared/control/attitude_params.hpp"

#include "shared/core/angle_units.hpp"

namespace fc {

std::string_view to_string(AttitudeConfigError e) {
  switch (e) {
    case AttitudeConfigError::None:
      return "ok";
    case AttitudeConfigError::MissingParam:
      return "parameter missing from the store";
    case AttitudeConfigError::AirspeedOrder:
      return "airspeeds must satisfy FW_AIRSPD_MIN <= FW_AIRSPD_TRIM <= FW_AIRSPD_MAX, MIN < MAX";
  }
  return "unknown error";
}

AttitudeConfigResult attitude_config(const ParamStore& store) {
  AttitudeConfigResult r;
  for (const ParamDef& d : kAttitudeParams) {
    if (!store.find(d.name)) return {AttitudeConfig{}, AttitudeConfigError::MissingParam, d.name};
  }
  for (const ParamDef& d : kAttitudeModeParams) {
    if (!store.find(d.name)) return {AttitudeConfig{}, AttitudeConfigError::MissingParam, d.name};
  }
  AttitudeConfig& c = r.config;
  c.airspeed = {store.get("FW_AIRSPD_MIN"), store.get("FW_AIRSPD_TRIM"),
                store.get("FW_AIRSPD_MAX")};
  if (!(c.airspeed.min_mps < c.airspeed.max_mps)) {
    return {AttitudeConfig{}, AttitudeConfigError::AirspeedOrder, "FW_AIRSPD_MAX"};
  }
  if (!(c.airspeed.min_mps <= c.airspeed.trim_mps && c.airspeed.trim_mps <= c.airspeed.max_mps)) {
    return {AttitudeConfig{}, AttitudeConfigError::AirspeedOrder, "FW_AIRSPD_TRIM"};
  }
  c.roll_tc_s = store.get("FW_R_TC");
  c.pitch_tc_s = store.get("FW_P_TC");
  c.roll = {store.get("FW_RR_P"), store.get("FW_RR_I"), store.get("FW_RR_FF"),
            store.get("FW_RR_IMAX")};
  c.pitch = {store.get("FW_PR_P"), store.get("FW_PR_I"), store.get("FW_PR_FF"),
             store.get("FW_PR_IMAX")};
  c.yaw = {store.get("FW_YR_P"), store.get("FW_YR_I"), store.get("FW_YR_FF"),
           store.get("FW_YR_IMAX")};
  c.rate_limits = {
      store.get("FW_R_RMAX") * kDegToRad<float>, store.get("FW_P_RMAX_POS") * kDegToRad<float>,
      store.get("FW_P_RMAX_NEG") * kDegToRad<float>, store.get("FW_Y_RMAX") * kDegToRad<float>};
  c.use_airspeed = store.get_int("FW_ARSP_MODE") == 0;
  c.roll_trim = {store.get("TRIM_ROLL"), store.get("FW_DTRIM_R_VMIN"),
                 store.get("FW_DTRIM_R_VMAX")};
  c.pitch_trim = {store.get("TRIM_PITCH"), store.get("FW_DTRIM_P_VMIN"),
                  store.get("FW_DTRIM_P_VMAX")};
  c.yaw_trim = {store.get("TRIM_YAW"), store.get("FW_DTRIM_Y_VMIN"), store.get("FW_DTRIM_Y_VMAX")};
  c.roll_to_yaw_ff = store.get("FW_RLL_TO_YAW_FF");
  c.man_roll_max_rad = store.get("FW_MAN_R_MAX") * kDegToRad<float>;
  c.man_pitch_max_rad = store.get("FW_MAN_P_MAX") * kDegToRad<float>;
  c.roll_sp_offset_rad = store.get("FW_RSP_OFF") * kDegToRad<float>;
  c.pitch_sp_offset_rad = store.get("FW_PSP_OFF") * kDegToRad<float>;
  return r;
}

}  // namespace fc
