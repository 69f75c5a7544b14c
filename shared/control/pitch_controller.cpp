// SPDX-License-Identifier: MIT
#include "shared/control/pitch_controller.hpp"

#include <cmath>

namespace fc {

float PitchController::angle_step(float pitch_sp_rad, float pitch_rad) {
  if (!(std::isfinite(pitch_sp_rad) && std::isfinite(pitch_rad))) return rate_sp_;
  angle_error_ = pitch_sp_rad - pitch_rad;
  rate_sp_ = angle_error_ / tc_s_;
  return rate_sp_;
}

}  // namespace fc
