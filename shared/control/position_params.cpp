// SPDX-License-Identifier: MIT
#include "shared/control/position_params.hpp"

#include <array>
#include <cmath>

#include "shared/core/angle_units.hpp"

namespace fc {
namespace {

/// Reads names from a store, remembering the first one that is missing.
class Reader {
 public:
  explicit Reader(const ParamStore& store) : store_(store) {}
  float get(std::string_view name) {
    const float v = store_.get(name);
    if (!std::isfinite(v) && missing_.empty()) missing_ = name;
    return v;
  }
  std::string_view missing() const { return missing_; }

 private:
  const ParamStore& store_;
  std::string_view missing_{};
};

}  // namespace

std::string_view to_string(PositionConfigError e) {
  switch (e) {
    case PositionConfigError::None:
      return "ok";
    case PositionConfigError::MissingParam:
      return "parameter missing from the store";
    case PositionConfigError::AirspeedOrder:
      return "need FW_AIRSPD_MIN <= FW_AIRSPD_TRIM <= FW_AIRSPD_MAX, MIN < MAX";
    case PositionConfigError::ThrottleOrder:
      return "need FW_THR_MIN <= FW_THR_CRUISE <= FW_THR_MAX, MIN < MAX";
    case PositionConfigError::SinkOrder:
      return "need FW_T_SINK_MIN <= FW_T_SINK_MAX";
    case PositionConfigError::RtlOrder:
      return "need RTL_DESCEND_ALT <= RTL_RETURN_ALT";
    case PositionConfigError::FlarePitchOrder:
      return "need FW_LND_FL_PMIN <= FW_LND_FL_PMAX";
  }
  return "unknown error";
}

PositionConfigResult position_config(const ParamStore& store) {
  PositionConfigResult result;
  Reader r(store);
  PositionControllerConfig c;

  c.l1.period_s = r.get("FW_L1_PERIOD");
  c.l1.damping = r.get("FW_L1_DAMPING");
  c.l1.roll_slew_max_rad_s = r.get("FW_L1_R_SLEW_MAX") * kDegToRad<float>;
  c.l1.roll_limit_rad = r.get("FW_R_LIM") * kDegToRad<float>;

  c.tecs.climb_rate_max_m_s = r.get("FW_T_CLMB_MAX");
  c.tecs.sink_rate_min_m_s = r.get("FW_T_SINK_MIN");
  c.tecs.sink_rate_max_m_s = r.get("FW_T_SINK_MAX");
  c.tecs.time_const_s = r.get("FW_T_TIME_CONST");
  c.tecs.throttle_time_const_s = r.get("FW_T_THRO_CONST");
  c.tecs.throttle_damping = r.get("FW_T_THR_DAMP");
  c.tecs.integrator_gain = r.get("FW_T_INTEG_GAIN");
  c.tecs.vert_accel_limit_m_s2 = r.get("FW_T_VERT_ACC");
  c.tecs.speed_omega_rad_s = r.get("FW_T_SPD_OMEGA");
  c.tecs.roll_to_throttle = r.get("FW_T_RLL2THR");
  c.tecs.speed_weight = r.get("FW_T_SPDWEIGHT");
  c.tecs.pitch_damping = r.get("FW_T_PTCH_DAMP");
  c.tecs.height_rate_p = r.get("FW_T_HRATE_P");
  c.tecs.height_rate_ff = r.get("FW_T_HRATE_FF");
  c.tecs.speed_rate_p = r.get("FW_T_SRATE_P");
  c.tecs.throttle_slew_per_s = r.get("FW_THR_SLEW_MAX");

  c.launch.enabled = r.get("LAUN_ALL_ON") >= 0.5F;
  c.launch.accel_threshold_m_s2 = r.get("LAUN_CAT_A");
  c.launch.time_threshold_s = r.get("LAUN_CAT_T");
  c.launch.motor_delay_s = r.get("LAUN_CAT_MDEL");
  c.launch.pitch_max_prethrottle_rad = r.get("LAUN_CAT_PMAX") * kDegToRad<float>;

  c.mission.acceptance_radius_m = r.get("NAV_ACC_RAD");
  c.mission.loiter_radius_m = r.get("NAV_LOITER_RAD");
  c.mission.alt_acceptance_m = r.get("NAV_FW_ALT_RAD");
  c.mission.takeoff_alt_m = r.get("MIS_TAKEOFF_ALT");
  c.mission.rtl_return_alt_m = r.get("RTL_RETURN_ALT");
  c.mission.rtl_descend_alt_m = r.get("RTL_DESCEND_ALT");
  c.mission.alt_acceptance_land_m = r.get("NAV_FW_ALTL_RAD");
  c.mission.landing.slope_rad = r.get("FW_LND_ANG") * kDegToRad<float>;
  c.mission.landing.h_virtual_m = r.get("FW_LND_HVIRT");
  c.mission.landing.flare_alt_m = r.get("FW_LND_FLALT");
  c.mission.landing.throttle_limit_alt_m = r.get("FW_LND_TLALT");
  c.mission.landing.heading_hold_distance_m = r.get("FW_LND_HHDIST");
  c.mission.landing.flare_pitch_min_rad = r.get("FW_LND_FL_PMIN") * kDegToRad<float>;
  c.mission.landing.flare_pitch_max_rad = r.get("FW_LND_FL_PMAX") * kDegToRad<float>;
  c.mission.landing.airspeed_scale = r.get("FW_LND_AIRSPD_SC");
  c.mission.landing.throttle_max = r.get("FW_THR_LND_MAX");

  c.ground_speed_min_m_s = r.get("FW_GND_SPD_MIN");
  c.airspeed_min_m_s = r.get("FW_AIRSPD_MIN");
  c.airspeed_trim_m_s = r.get("FW_AIRSPD_TRIM");
  c.airspeed_max_m_s = r.get("FW_AIRSPD_MAX");
  c.throttle_min = r.get("FW_THR_MIN");
  c.throttle_max = r.get("FW_THR_MAX");
  c.throttle_cruise = r.get("FW_THR_CRUISE");
  c.throttle_idle = r.get("FW_THR_IDLE");
  c.pitch_min_rad = r.get("FW_P_LIM_MIN") * kDegToRad<float>;
  c.pitch_max_rad = r.get("FW_P_LIM_MAX") * kDegToRad<float>;
  c.mission.pitch_max_rad = c.pitch_max_rad;  // the take-off item's pitch is checked against it
  c.climbout_diff_m = r.get("FW_CLMBOUT_DIFF");
  c.takeoff_pitch_min_rad = r.get("FW_TKO_PITCH_MIN") * kDegToRad<float>;
  c.takeoff_nav_alt_m = r.get("RWTO_NAV_ALT");

  if (!r.missing().empty()) {
    result.error = PositionConfigError::MissingParam;
    result.offending_name = r.missing();
    return result;  // defaults
  }
  // Orders the laws divide by or clamp between (a clamp with lo > hi is undefined behaviour).
  if (!(c.airspeed_min_m_s < c.airspeed_max_m_s)) {
    result.error = PositionConfigError::AirspeedOrder;
    result.offending_name = "FW_AIRSPD_MIN";
  } else if (!(c.airspeed_min_m_s <= c.airspeed_trim_m_s &&
               c.airspeed_trim_m_s <= c.airspeed_max_m_s)) {
    result.error = PositionConfigError::AirspeedOrder;
    result.offending_name = "FW_AIRSPD_TRIM";
  } else if (!(c.throttle_min < c.throttle_max)) {
    result.error = PositionConfigError::ThrottleOrder;
    result.offending_name = "FW_THR_MIN";
  } else if (!(c.throttle_min <= c.throttle_cruise && c.throttle_cruise <= c.throttle_max)) {
    result.error = PositionConfigError::ThrottleOrder;
    result.offending_name = "FW_THR_CRUISE";
  } else if (!(c.tecs.sink_rate_min_m_s <= c.tecs.sink_rate_max_m_s)) {
    result.error = PositionConfigError::SinkOrder;
    result.offending_name = "FW_T_SINK_MIN";
  } else if (!(c.mission.rtl_descend_alt_m <= c.mission.rtl_return_alt_m)) {
    result.error = PositionConfigError::RtlOrder;
    result.offending_name = "RTL_DESCEND_ALT";
  } else if (!(c.mission.landing.flare_pitch_min_rad <= c.mission.landing.flare_pitch_max_rad)) {
    result.error = PositionConfigError::FlarePitchOrder;
    result.offending_name = "FW_LND_FL_PMIN";
  }
  if (result.ok()) result.config = c;
  return result;
}

}  // namespace fc
