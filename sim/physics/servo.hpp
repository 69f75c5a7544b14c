// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/physics/airframe.hpp"

namespace sim {

/// A position servo: follows its command at a bounded slew rate inside its deflection limit.
class Servo {
 public:
  Servo() = default;
  explicit Servo(const ServoDef& def) : def_(def) {}

  /// `command` in [-1, 1] (clamped; non-finite holds the last angle); returns the angle, rad.
  double step(double command, double dt_s) {
    // At rest on an unchanged command (most steps between control ticks): nothing moves.
    if (command == command_ && angle_rad_ == target_rad_) return angle_rad_;
    command_ = command;
    if (std::isfinite(command)) {
      target_rad_ = std::clamp(command, -1.0, 1.0) * def_.limit_rad;
    }
    const double max_step = def_.rate_rad_s * dt_s;
    angle_rad_ += std::clamp(target_rad_ - angle_rad_, -max_step, max_step);
    return angle_rad_;
  }
  double angle_rad() const { return angle_rad_; }
  void reset(double angle_rad) {
    angle_rad_ = target_rad_ = angle_rad;
    command_ = std::numeric_limits<double>::quiet_NaN();  // the next command is taken
  }

 private:
  ServoDef def_;
  double angle_rad_ = 0.0;
  double target_rad_ = 0.0;
  double command_ = std::numeric_limits<double>::quiet_NaN();  ///< the last command stepped
};

}  // namespace sim
