// SPDX-License-Identifier: MIT
#include "shared/failsafe/gps_failure_params.hpp"

#include <cmath>

#include "shared/core/angle_units.hpp"

namespace fc {

std::string_view to_string(GpsFailureConfigError e) {
  switch (e) {
    case GpsFailureConfigError::None:
      return "ok";
    case GpsFailureConfigError::MissingParam:
      return "parameter missing from the store";
  }
  return "unknown";
}

GpsFailureConfigResult load_gps_failure_config(const ParamStore& store) {
  GpsFailureConfigResult r;
  for (const ParamDef& d : kGpsFailureParams) {
    if (!store.find(d.name)) {
      r.error = GpsFailureConfigError::MissingParam;
      r.param = d.name;
      return r;
    }
  }
  r.config.roll_rad = store.get("NAV_GPSF_R") * kDegToRad<float>;
  r.config.pitch_rad = store.get("NAV_GPSF_P") * kDegToRad<float>;
  r.config.thrust = store.get("NAV_GPSF_TR");
  // At most 3600 s (the store's bound): 3.6e9 us fits 32 bits.
  r.config.termination_us =
      static_cast<std::uint32_t>(std::llround(store.get("NAV_GPSF_LT") * 1.0e6F));
  return r;
}

}  // namespace fc
