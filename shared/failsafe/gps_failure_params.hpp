// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/core/angle_units.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// The GPS-failure glide (PX4 v1.10's navigator GpsFailure mode, AUTO_LANDGPSFAIL) with v1.10's
/// names, defaults and bounds (gpsfailure_params.c): a fixed attitude and thrust, flown while the
/// global position is invalid. After NAV_GPSF_LT s v1.10 requests flight termination, which its
/// commander ignores while CBRK_FLIGHTTERM is at its default (engaged); this firmware has no such
/// breaker and logs the request (FlightStatus::gps_failure_termination_us) without terminating.
inline constexpr std::array<ParamDef, 4> kGpsFailureParams{{
    {"NAV_GPSF_LT", ParamType::Float, 0.0F, 0.0F, 3600.0F, "s",
     "GPS failure: glide this long, then request termination (logged, ignored as v1.10 does "
     "with CBRK_FLIGHTTERM at its default); 0 = never"},
    {"NAV_GPSF_R", ParamType::Float, 15.0F, 0.0F, 30.0F, "deg",
     "GPS failure glide: fixed bank angle (right wing down)"},
    {"NAV_GPSF_P", ParamType::Float, 0.0F, -30.0F, 30.0F, "deg",
     "GPS failure glide: fixed pitch angle"},
    {"NAV_GPSF_TR", ParamType::Float, 0.0F, 0.0F, 1.0F, "", "GPS failure glide: thrust, 0..1"},
}};
static_assert(param_table_valid(kGpsFailureParams));

struct GpsFailureConfig {
  float roll_rad = 15.0F * kDegToRad<float>;  ///< NAV_GPSF_R
  float pitch_rad = 0.0F;                     ///< NAV_GPSF_P
  float thrust = 0.0F;                        ///< NAV_GPSF_TR
  std::uint32_t termination_us = 0;           ///< NAV_GPSF_LT, 0 = never
};

enum class GpsFailureConfigError : std::uint8_t { None, MissingParam };
std::string_view to_string(GpsFailureConfigError e);

struct GpsFailureConfigResult {
  GpsFailureConfig config{};
  GpsFailureConfigError error = GpsFailureConfigError::None;
  std::string_view param;  ///< the parameter concerned, if any
  constexpr bool ok() const { return error == GpsFailureConfigError::None; }
};

/// Reads kGpsFailureParams (values already range-checked by the store); the time rounds to
/// whole us.
GpsFailureConfigResult load_gps_failure_config(const ParamStore& store);

}  // namespace fc
