// SPDX-License-Identifier: MIT
#include "shared/control/airspeed_scaling.hpp"

#include <algorithm>
#include <cmath>

namespace fc {
namespace {
constexpr float kIasFloorMps = 0.5F;
}  // namespace

AirspeedScaling airspeed_scaling(float ias_mps, bool ias_valid, bool use_airspeed,
                                 const AirspeedLimits& limits) {
  const bool usable = use_airspeed && ias_valid && std::isfinite(ias_mps);
  AirspeedScaling s;
  // PX4: "prevent numerical drama by requiring 0.5 m/s minimal speed" on the measured IAS.
  s.airspeed_mps = usable ? std::fmax(ias_mps, kIasFloorMps) : limits.trim_mps;
  // fmax/fmin instead of std::clamp: stays defined even if a caller bypassed the loader's check.
  const float bounded = std::fmax(std::fmin(s.airspeed_mps, limits.max_mps), limits.min_mps);
  s.scaler = bounded > 0.0F ? limits.trim_mps / bounded : 1.0F;
  return s;
}

}  // namespace fc
