// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/params/param_def.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// What the vehicle does on a geofence breach (PX4 v1.10 GF_ACTION, geofence_result's
/// GF_ACTION_* constants).
enum class GeofenceAction : std::uint8_t {
  None = 0,
  Warn = 1,
  Hold = 2,
  Return = 3,
  Terminate = 4
};

/// The geofence parameters with PX4 v1.10's names, defaults and bounds (navigator's
/// geofence_params.c). GF_ACTION 4 (terminate) is in v1.10's range but refused by
/// load_geofence_config: v1.10 terminates only with its CBRK_FLIGHTTERM circuit breaker cleared,
/// which this firmware does not have.
inline constexpr std::array<ParamDef, 3> kGeofenceParams{{
    {"GF_ACTION", ParamType::Int32, 1.0F, 0.0F, 4.0F, "",
     "Geofence breach action: 0 none, 1 warning, 2 hold (loiter), 3 return; 4 terminate is "
     "refused"},
    {"GF_MAX_HOR_DIST", ParamType::Float, 0.0F, 0.0F, 10000.0F, "m",
     "Breach when this far from home or farther, horizontally (0 = off)"},
    {"GF_MAX_VER_DIST", ParamType::Float, 0.0F, 0.0F, 1000.0F, "m",
     "Breach when this high above home or higher (0 = off)"},
}};
static_assert(param_table_valid(kGeofenceParams));

struct GeofenceConfig {
  GeofenceAction action = GeofenceAction::Warn;  ///< GF_ACTION
  float max_hor_dist_m = 0.0F;                   ///< GF_MAX_HOR_DIST, 0 = off
  float max_ver_dist_m = 0.0F;                   ///< GF_MAX_VER_DIST, 0 = off
};

enum class GeofenceConfigError : std::uint8_t {
  None,
  MissingParam,
  TerminateRefused,  ///< GF_ACTION 4
};
std::string_view to_string(GeofenceConfigError e);

struct GeofenceConfigResult {
  GeofenceConfig config{};
  GeofenceConfigError error = GeofenceConfigError::None;
  std::string_view param;  ///< the parameter concerned, if any
  constexpr bool ok() const { return error == GeofenceConfigError::None; }
};

/// Reads kGeofenceParams from a store whose table includes them.
GeofenceConfigResult load_geofence_config(const ParamStore& store);

}  // namespace fc
