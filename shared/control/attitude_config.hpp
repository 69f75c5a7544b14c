// SPDX-License-Identifier: MIT
#pragma once
#include "shared/control/airspeed_scaling.hpp"
#include "shared/control/rate_limits.hpp"
#include "shared/control/rate_pi_controller.hpp"

namespace fc {

/// Trim of one axis: TRIM_* plus the airspeed-interpolated FW_DTRIM_*_VMIN / _VMAX increments
/// (reached at FW_AIRSPD_MIN and FW_AIRSPD_MAX, zero at trim airspeed). Normalised output units.
struct AxisTrim {
  float trim = 0.0F;
  float delta_at_vmin = 0.0F;
  float delta_at_vmax = 0.0F;
};

/// Everything the attitude controller needs, in SI units and radians (the parameters stay in PX4
/// units; attitude_config() converts). Defaults are PX4 v1.10's.
struct AttitudeConfig {
  float roll_tc_s = 0.4F;                    ///< FW_R_TC
  float pitch_tc_s = 0.4F;                   ///< FW_P_TC
  RateGains roll{0.05F, 0.1F, 0.5F, 0.2F};   ///< FW_RR_P / I / FF / IMAX
  RateGains pitch{0.08F, 0.1F, 0.5F, 0.4F};  ///< FW_PR_P / I / FF / IMAX
  RateGains yaw{0.05F, 0.1F, 0.3F, 0.2F};    ///< FW_YR_P / I / FF / IMAX
  /// FW_R_RMAX 70, FW_P_RMAX_POS 60, FW_P_RMAX_NEG 60, FW_Y_RMAX 50 deg/s, here in rad/s.
  BodyRateLimits rate_limits{1.2217305F, 1.0471976F, 1.0471976F, 0.87266463F};
  AirspeedLimits airspeed{};    ///< FW_AIRSPD_MIN / TRIM / MAX
  bool use_airspeed = true;     ///< FW_ARSP_MODE == 0
  AxisTrim roll_trim{};         ///< TRIM_ROLL, FW_DTRIM_R_VMIN / VMAX
  AxisTrim pitch_trim{};        ///< TRIM_PITCH, FW_DTRIM_P_VMIN / VMAX
  AxisTrim yaw_trim{};          ///< TRIM_YAW, FW_DTRIM_Y_VMIN / VMAX
  float roll_to_yaw_ff = 0.0F;  ///< FW_RLL_TO_YAW_FF, yaw demand per unit roll demand
  /// Stabilized-mode stick mapping, for the application (FW_MAN_R_MAX, FW_MAN_P_MAX, FW_RSP_OFF,
  /// FW_PSP_OFF), rad.
  float man_roll_max_rad = 0.78539816F;
  float man_pitch_max_rad = 0.78539816F;
  float roll_sp_offset_rad = 0.0F;
  float pitch_sp_offset_rad = 0.0F;
};

}  // namespace fc
