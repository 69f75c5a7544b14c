// SPDX-License-Identifier: MIT
#pragma once

namespace fc {

/// PX4 v1.10's fixed-wing landing geometry (lib/landing_slope): a straight glide slope that ends in
/// an exponential flare aimed at a point HVIRT below the ground, so the flare meets the slope with
/// the same gradient and reaches the ground at a finite sink rate. Distances are horizontal, to the
/// landing point, m; altitudes are above the landing point, m.
///   H0 = FLALT + HVIRT, d1 = FLALT / tan(ANG), c = H0 d1 / FLALT, L = -ln(HVIRT / H0) c,
///   slope(d) = (d - (L - d1)) tan(ANG), flare(d) = H0 exp(-max(0, L - d) / c) - HVIRT.
class LandingSlope {
 public:
  /// slope_rad: FW_LND_ANG; flare_alt_m: FW_LND_FLALT; h_virtual_m: FW_LND_HVIRT;
  /// throttle_limit_alt_m: FW_LND_TLALT (< 0: 0.66 FW_LND_FLALT, as PX4).
  void configure(float slope_rad, float flare_alt_m, float h_virtual_m, float throttle_limit_alt_m);

  float slope_rad() const { return slope_rad_; }
  float flare_alt_m() const { return flare_alt_m_; }        ///< flare starts below this height
  float motor_limit_alt_m() const { return motor_lim_m_; }  ///< FW_THR_LND_MAX applies below
  float flare_length_m() const { return flare_length_m_; }  ///< L: flare start to touchdown
  /// Horizontal distance at which the slope meets the flare-start height (d1).
  float flare_start_distance_m() const { return d1_; }

  /// Height of the glide slope at distance d (may be negative close in).
  float slope_altitude(float distance_m) const;
  /// Height of the flare curve at distance d (0 at the landing point).
  float flare_altitude(float distance_m) const;
  /// PX4's "Save" variants: 0 once the landing point is behind (the bearing to it differs from the
  /// approach bearing by 90 deg or more).
  float slope_altitude_save(float distance_m, bool passed) const {
    return passed ? 0.0F : slope_altitude(distance_m);
  }
  float flare_altitude_save(float distance_m, bool passed) const {
    return passed ? 0.0F : flare_altitude(distance_m);
  }

 private:
  float slope_rad_ = 0.0F;
  float tan_slope_ = 0.0F;
  float flare_alt_m_ = 0.0F;
  float h_virtual_m_ = 0.0F;
  float motor_lim_m_ = 0.0F;
  float h0_ = 0.0F;
  float d1_ = 0.0F;
  float c_ = 0.0F;
  float flare_length_m_ = 0.0F;
  float delta_d_ = 0.0F;  ///< L - d1: where the slope reaches 0
};

}  // namespace fc
