// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <cmath>

#include "sim/physics/airframe.hpp"

namespace sim {

/// Motor and propeller: first-order rotor speed (separate up/down time constants), thrust
/// T = k w^2 scaled by (1 - V/V0), and the reaction torque on the airframe.
class Propeller {
 public:
  Propeller() = default;
  explicit Propeller(const PropellerDef& def) : def_(def) {}

  /// `throttle` in [0, 1] (clamped; non-finite = 0); `axial_speed_m_s` is the airspeed along the
  /// thrust axis. Advances the rotor by dt_s and returns the thrust, N.
  double step(double throttle, double axial_speed_m_s, double dt_s) {
    const double thr = std::isfinite(throttle) ? std::clamp(throttle, 0.0, 1.0) : 0.0;
    const double target = thr * def_.max_rate_rad_s;
    if (dt_s != gain_dt_s_) {
      // Exact discretisation of the first-order lag, stable for any dt (cached: dt is fixed).
      gain_up_ = 1.0 - std::exp(-dt_s / def_.tau_up_s);
      gain_down_ = 1.0 - std::exp(-dt_s / def_.tau_down_s);
      gain_dt_s_ = dt_s;
    }
    rate_rad_s_ += (target - rate_rad_s_) * (target > rate_rad_s_ ? gain_up_ : gain_down_);
    const double falloff =
        std::clamp(1.0 - std::abs(axial_speed_m_s) / def_.zero_thrust_speed_m_s, 0.0, 1.0);
    thrust_n_ = def_.thrust_coeff * rate_rad_s_ * rate_rad_s_ * falloff;
    return thrust_n_;
  }
  double thrust_n() const { return thrust_n_; }
  /// Reaction torque about the thrust axis, N m (a right-hand propeller rolls the airframe left).
  double reaction_torque_nm() const { return -def_.moment_coeff * thrust_n_; }
  double rate_rad_s() const { return rate_rad_s_; }
  const PropellerDef& def() const { return def_; }

 private:
  PropellerDef def_;
  double rate_rad_s_ = 0.0;
  double thrust_n_ = 0.0;
  double gain_dt_s_ = -1.0;
  double gain_up_ = 0.0;
  double gain_down_ = 0.0;
};

}  // namespace sim
