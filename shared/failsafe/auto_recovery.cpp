// SPDX-License-Identifier: MIT
#include "shared/failsafe/auto_recovery.hpp"

#include <algorithm>
#include <cmath>

namespace fc {

void AutoRecovery::enter(RecoveryStage s, const RecoveryPoint& at, float time_s) {
  stage_ = s;
  target_ = at;
  time_left_s_ = std::max(time_s, 0.0F);  // PX4: a negative wait is no wait
  reached_ = false;
}

RecoveryStage AutoRecovery::start_rc(const Eigen::Vector2f& pos_ne, float alt_m) {
  // PX4 RCLoss::on_activation: a fresh start, stay_in_failsafe cleared by the mode's first run.
  stay_in_failsafe_ = false;
  if (config_.rc_loiter_time_s > 0.0F) {
    enter(RecoveryStage::RcLoiter, RecoveryPoint{pos_ne, alt_m}, config_.rc_loiter_time_s);
  } else {
    enter(RecoveryStage::Terminate, RecoveryPoint{pos_ne, alt_m}, 0.0F);
    stay_in_failsafe_ = true;
  }
  return stage_;
}

RecoveryStage AutoRecovery::start_dl(std::uint32_t dl_losses) {
  stay_in_failsafe_ = false;
  if (dl_losses > config_.max_dl_losses) {
    // Too many losses: straight to the airfield home, and stay there when the link returns.
    enter(RecoveryStage::AirfieldHome, config_.airfield_home, config_.airfield_home_time_s);
    stay_in_failsafe_ = true;
  } else if (config_.skip_comms_hold) {
    enter(RecoveryStage::AirfieldHome, config_.airfield_home, config_.airfield_home_time_s);
  } else {
    enter(RecoveryStage::CommsHold, config_.comms_hold, config_.comms_hold_time_s);
  }
  return stage_;
}

RecoveryStage AutoRecovery::update(float dt_s, const Eigen::Vector2f& pos_ne, float alt_m,
                                   float acceptance_m, float alt_acceptance_m) {
  if (stage_ == RecoveryStage::None || stage_ == RecoveryStage::Terminate) return stage_;
  if (!reached_) {
    // PX4 mission_block, loiter items: 3-D distance within the acceptance radius and the height
    // within NAV_FW_ALT_RAD; the wait starts on that step.
    const float d = (pos_ne - target_.ne).norm();
    const float dz = std::fabs(alt_m - target_.alt_m);
    reached_ = std::sqrt(d * d + dz * dz) <= acceptance_m && dz <= alt_acceptance_m;
    if (!reached_ || time_left_s_ > 0.0F) return stage_;
  } else if (dt_s > 0.0F) {
    time_left_s_ = std::max(time_left_s_ - dt_s, 0.0F);
  }
  if (time_left_s_ > 0.0F) return stage_;
  // The loiter is over: PX4's advance_rcl() / advance_dll().
  switch (stage_) {
    case RecoveryStage::CommsHold:
      enter(RecoveryStage::AirfieldHome, config_.airfield_home, config_.airfield_home_time_s);
      stay_in_failsafe_ = true;
      break;
    case RecoveryStage::RcLoiter:
    case RecoveryStage::AirfieldHome:
      enter(RecoveryStage::Terminate, target_, 0.0F);
      stay_in_failsafe_ = true;
      break;
    case RecoveryStage::None:
    case RecoveryStage::Terminate:
      break;
  }
  return stage_;
}

}  // namespace fc
