// SPDX-License-Identifier: MIT
#pragma once

namespace fc {

/// FW_AIRSPD_MIN / TRIM / MAX, m/s (indicated).
struct AirspeedLimits {
  float min_mps = 10.0F;
  float trim_mps = 15.0F;
  float max_mps = 20.0F;
};

/// The airspeed the attitude loops use and the gain scaler derived from it.
struct AirspeedScaling {
  float airspeed_mps = 15.0F;  ///< IAS when usable, else trim, m/s
  float scaler = 1.0F;         ///< S = trim / clamp(airspeed, min, max)
};

/// PX4 v1.10 rule: IAS is used only when valid, finite and FW_ARSP_MODE = 0 (`use_airspeed`);
/// otherwise the loops fly as if at trim, so S = 1.
AirspeedScaling airspeed_scaling(float ias_mps, bool ias_valid, bool use_airspeed,
                                 const AirspeedLimits& limits);

}  // namespace fc
