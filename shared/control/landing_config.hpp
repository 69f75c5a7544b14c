// SPDX-License-Identifier: MIT
#pragma once
#include "shared/control/landing_slope.hpp"

namespace fc {

/// PX4 v1.10's fixed-wing landing settings (fw_pos_control_l1_params.c), SI units, v1.10 defaults.
/// FW_LND_USETER is left out: over the simulator's flat ground the terrain height is the landing
/// item's altitude, which is what FW_LND_USETER = 0 uses, so the parameter would do nothing.
struct LandingConfig {
  float slope_rad = 0.08726646F;            ///< FW_LND_ANG (5 deg): glide slope
  float h_virtual_m = 10.0F;                ///< FW_LND_HVIRT: flare aims this far below ground
  float flare_alt_m = 3.0F;                 ///< FW_LND_FLALT: flare starts below this height
  float throttle_limit_alt_m = -1.0F;       ///< FW_LND_TLALT (< 0: 0.66 FW_LND_FLALT)
  float heading_hold_distance_m = 15.0F;    ///< FW_LND_HHDIST: heading hold this close (0 off)
  float flare_pitch_min_rad = 0.04363323F;  ///< FW_LND_FL_PMIN (2.5 deg)
  float flare_pitch_max_rad = 0.26179939F;  ///< FW_LND_FL_PMAX (15 deg)
  float airspeed_scale = 1.3F;              ///< FW_LND_AIRSPD_SC: approach speed / FW_AIRSPD_MIN
  float throttle_max = 1.0F;                ///< FW_THR_LND_MAX: below the throttle-limit height

  LandingSlope slope() const {
    LandingSlope s;
    s.configure(slope_rad, flare_alt_m, h_virtual_m, throttle_limit_alt_m);
    return s;
  }
};

}  // namespace fc
