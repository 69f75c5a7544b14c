// SPDX-License-Identifier: MIT
#include "shared/control/launch_detector.hpp"

namespace fc {

LaunchDetector::LaunchDetector(const LaunchConfig& config) : config_(config) {}

void LaunchDetector::configure(const LaunchConfig& config) {
  config_ = config;
}

void LaunchDetector::reset() {
  state_ = LaunchState::Waiting;
  accel_time_s_ = 0.0F;
  motor_delay_s_ = 0.0F;
}

LaunchState LaunchDetector::update(float dt_s, float accel_x_m_s2) {
  if (!config_.enabled) {
    state_ = LaunchState::MotorsEnabled;  // PX4: no detection -> fly
    return state_;
  }
  switch (state_) {
    case LaunchState::Waiting:
      // The push must be strong enough for long enough without a break (a bump resets it).
      if (accel_x_m_s2 > config_.accel_threshold_m_s2) {
        accel_time_s_ += dt_s;
        if (accel_time_s_ > config_.time_threshold_s) {
          state_ = config_.motor_delay_s > 0.0F ? LaunchState::ControlEnabled
                                                : LaunchState::MotorsEnabled;
        }
      } else {
        accel_time_s_ = 0.0F;
        motor_delay_s_ = 0.0F;
      }
      break;
    case LaunchState::ControlEnabled:
      // The propeller stays at idle until the aircraft is clear of the launcher / the hand.
      motor_delay_s_ += dt_s;
      if (motor_delay_s_ > config_.motor_delay_s) state_ = LaunchState::MotorsEnabled;
      break;
    case LaunchState::MotorsEnabled:
      break;
  }
  return state_;
}

float LaunchDetector::pitch_max(float default_rad) const {
  return state_ == LaunchState::MotorsEnabled ? default_rad : config_.pitch_max_prethrottle_rad;
}

}  // namespace fc
