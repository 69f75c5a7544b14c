// SPDX-License-Identifier: MIT
#include "shared/control/landing_slope.hpp"

#include <algorithm>
#include <cmath>

namespace fc {

void LandingSlope::configure(float slope_rad, float flare_alt_m, float h_virtual_m,
                             float throttle_limit_alt_m) {
  slope_rad_ = slope_rad;
  tan_slope_ = std::tan(slope_rad);
  flare_alt_m_ = flare_alt_m;
  h_virtual_m_ = h_virtual_m;
  motor_lim_m_ = throttle_limit_alt_m < 0.0F ? 0.66F * flare_alt_m : throttle_limit_alt_m;
  h0_ = flare_alt_m_ + h_virtual_m_;
  d1_ = flare_alt_m_ / tan_slope_;
  c_ = h0_ * d1_ / flare_alt_m_;
  flare_length_m_ = -std::log(h_virtual_m_ / h0_) * c_;
  delta_d_ = flare_length_m_ - d1_;
}

float LandingSlope::slope_altitude(float distance_m) const {
  return (distance_m - delta_d_) * tan_slope_;
}

float LandingSlope::flare_altitude(float distance_m) const {
  return h0_ * std::exp(-std::max(0.0F, flare_length_m_ - distance_m) / c_) - h_virtual_m_;
}

}  // namespace fc
