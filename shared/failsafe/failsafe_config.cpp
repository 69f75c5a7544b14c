// SPDX-License-Identifier: MIT
#include "shared/failsafe/failsafe_config.hpp"

#include <cmath>

#include "shared/failsafe/failsafe_params.hpp"

namespace fc {
namespace {

std::uint32_t seconds_to_us(float s) {
  return static_cast<std::uint32_t>(std::lround(s * 1.0e6F));
}

constexpr float kEarthRadiusM = 6'371'000.0F;
constexpr float kRadPerDegE7 = 1e-7F * 3.14159265F / 180.0F;

/// A recovery point from its parameters: projected about home, the height above it.
RecoveryPoint recovery_point(const ParamStore& params, const GeoFix& home, std::string_view lat,
                             std::string_view lon, std::string_view alt) {
  RecoveryPoint p;
  p.ne = project_from_home(home, params.get_int(lat), params.get_int(lon));
  p.alt_m = params.get(alt) - static_cast<float>(home.alt_mm) * 1e-3F;
  return p;
}

/// The check of a point NAV_DLL_ACT 4 flies; the error names its latitude or its altitude.
FailsafeConfigResult check_point(const RecoveryPoint& p, std::string_view lat,
                                 std::string_view alt) {
  if (!(p.ne.norm() <= kMaxRecoveryDistanceM)) {
    return {{}, FailsafeConfigError::RecoveryPointFar, lat};
  }
  if (p.alt_m < 0.0F) return {{}, FailsafeConfigError::RecoveryPointLow, alt};
  return {};
}

}  // namespace

Eigen::Vector2f project_from_home(const GeoFix& home, std::int32_t lat_e7, std::int32_t lon_e7) {
  // Integer differences first: exact, and small enough for a float near home.
  const auto dlat = static_cast<float>(static_cast<std::int64_t>(lat_e7) - home.lat_e7);
  const auto dlon = static_cast<float>(static_cast<std::int64_t>(lon_e7) - home.lon_e7);
  const float m_per_e7 = kEarthRadiusM * kRadPerDegE7;
  const float cos_lat0 = std::cos(static_cast<float>(home.lat_e7) * kRadPerDegE7);
  return {dlat * m_per_e7, dlon * m_per_e7 * cos_lat0};
}

std::string_view to_string(FailsafeConfigError e) {
  switch (e) {
    case FailsafeConfigError::None:
      return "ok";
    case FailsafeConfigError::MissingParam:
      return "parameter missing from the store";
    case FailsafeConfigError::RecoveryPointFar:
      return "NAV_DLL_ACT 4 flies to this point, which is more than 50 km from home; set it near "
             "home";
    case FailsafeConfigError::RecoveryPointLow:
      return "NAV_DLL_ACT 4 flies to this point, whose altitude (AMSL) is below home's; set it "
             "above home";
  }
  return "?";
}

FailsafeConfigResult load_failsafe_config(const ParamStore& params, const GeoFix& home) {
  FailsafeConfigResult r;
  for (const ParamDef& d : kFailsafeParams) {
    if (!params.find(d.name)) return {{}, FailsafeConfigError::MissingParam, d.name};
  }
  FailsafeConfig& c = r.config;
  c.rc_loss_timeout_us = seconds_to_us(params.get("COM_RC_LOSS_T"));
  c.dl_loss_timeout_us = static_cast<std::uint32_t>(params.get_int("COM_DL_LOSS_T")) * 1'000'000U;
  c.rc_loss_action = static_cast<LinkLossAction>(params.get_int("NAV_RCL_ACT"));
  c.dl_loss_action = static_cast<LinkLossAction>(params.get_int("NAV_DLL_ACT"));
  c.rc_fails_thr_us = static_cast<std::uint16_t>(params.get_int("RC_FAILS_THR"));
  const std::int32_t ch = params.get_int("RC_MAP_FAILSAFE");
  c.rc_fails_channel = ch == 0 ? kThrottleChannel : static_cast<std::uint8_t>(ch);
  c.state_loss_timeout_us = seconds_to_us(params.get("FW_FS_STATE_T"));

  AutoRecoveryConfig& a = c.recovery;
  a.rc_loiter_time_s = params.get("NAV_RCL_LT");
  a.comms_hold = recovery_point(params, home, "NAV_DLL_CH_LAT", "NAV_DLL_CH_LON", "NAV_DLL_CH_ALT");
  a.comms_hold_time_s = params.get("NAV_DLL_CH_T");
  a.airfield_home = recovery_point(params, home, "NAV_AH_LAT", "NAV_AH_LON", "NAV_AH_ALT");
  a.airfield_home_time_s = params.get("NAV_DLL_AH_T");
  a.max_dl_losses = static_cast<std::uint16_t>(params.get_int("NAV_DLL_N"));
  a.skip_comms_hold = params.get_int("NAV_DLL_CHSK") != 0;
  if (c.dl_loss_action == LinkLossAction::AutoRecover) {
    // Only the points it flies: the comms hold unless skipped; the airfield home always.
    if (!a.skip_comms_hold) {
      if (auto e = check_point(a.comms_hold, "NAV_DLL_CH_LAT", "NAV_DLL_CH_ALT"); !e.ok()) return e;
    }
    if (auto e = check_point(a.airfield_home, "NAV_AH_LAT", "NAV_AH_ALT"); !e.ok()) return e;
  }
  return r;
}

}  // namespace fc
