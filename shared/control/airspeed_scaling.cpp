// SPDX-License-Identifier: MIT
#include "shared/control/airspeed_scaling.hpp"

#include <algorithm>
#include <cmath>

namespace fc {

AirspeedScaling airspeed_scaling(float ias_mps, bool ias_valid, bool use_airspeed,
                                 const AirspeedLimits& limits) {
  const bool usable = use_airspeed && ias_valid && std::isfinite(ias_mps);
  AirspeedScaling s;
  s.airspeed_mps = usable ? ias_mps : limits.trim_mps;
  // fmax/fmin instead of std::clamp: stays defined even if a caller bypassed the loader's check.
  const float bounded = std::fmax(std::fmin(s.airspeed_mps, limits.max_mps), limits.min_mps);
  s.scaler = bounded > 0.0F ? limits.trim_mps / bounded : 1.0F;
  return s;
}

}  // namespace fc
