// SPDX-License-Identifier: MIT
#include "shared/control/roll_controller.hpp"

#include <cmath>

namespace fc {

float RollController::angle_step(float roll_sp_rad, float roll_rad) {
  if (!(std::isfinite(roll_sp_rad) && std::isfinite(roll_rad))) return rate_sp_;
  angle_error_ = roll_sp_rad - roll_rad;
  rate_sp_ = angle_error_ / tc_s_;
  return rate_sp_;
}

}  // namespace fc
