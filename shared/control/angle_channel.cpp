// SPDX-License-Identifier: MIT
#include "shared/control/angle_channel.hpp"

#include <cmath>

namespace fc {

float AngleChannel::angle_step(float angle_sp_rad, float angle_rad) {
  if (!(std::isfinite(angle_sp_rad) && std::isfinite(angle_rad))) return rate_sp_;
  angle_error_ = angle_sp_rad - angle_rad;
  rate_sp_ = angle_error_ / tc_s_;
  return rate_sp_;
}

}  // namespace fc
