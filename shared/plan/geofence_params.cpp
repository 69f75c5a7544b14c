// SPDX-License-Identifier: MIT
#include "shared/plan/geofence_params.hpp"

namespace fc {

std::string_view to_string(GeofenceConfigError e) {
  switch (e) {
    case GeofenceConfigError::None:
      return "ok";
    case GeofenceConfigError::MissingParam:
      return "parameter missing from the store";
    case GeofenceConfigError::TerminateRefused:
      return "GF_ACTION 4 (terminate) is refused: PX4 v1.10 terminates only with its "
             "CBRK_FLIGHTTERM circuit breaker cleared, which this firmware does not have; use 0 "
             "(none), 1 (warning), 2 (hold) or 3 (return)";
  }
  return "unknown";
}

GeofenceConfigResult load_geofence_config(const ParamStore& store) {
  GeofenceConfigResult r;
  for (const ParamDef& d : kGeofenceParams) {
    if (!store.find(d.name)) {
      r.error = GeofenceConfigError::MissingParam;
      r.param = d.name;
      return r;
    }
  }
  const std::int32_t action = store.get_int("GF_ACTION");
  if (action == static_cast<std::int32_t>(GeofenceAction::Terminate)) {
    r.error = GeofenceConfigError::TerminateRefused;
    r.param = "GF_ACTION";
    return r;
  }
  r.config.action = static_cast<GeofenceAction>(action);  // the store keeps it in [0, 4]
  r.config.max_hor_dist_m = store.get("GF_MAX_HOR_DIST");
  r.config.max_ver_dist_m = store.get("GF_MAX_VER_DIST");
  return r;
}

}  // namespace fc
