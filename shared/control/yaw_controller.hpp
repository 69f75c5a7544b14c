// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <cmath>

#include "shared/control/rate_pi_controller.hpp"

namespace fc {

/// PX4 v1.10 yaw channel (ECL_YawController, COORD_METHOD_OPEN): coordinated-turn yaw rate, then
/// its own rate-loop form.
///   angle:  psi_dot_sp = tan(phi_c) cos(theta) g / max(V, Vmin),
///           phi_c = roll clamped to +-80 deg and to +-|phi_sp|; when inverted (|phi| > 90 deg)
///           the previous setpoint is kept.
///   rate:   RatePiController in its yaw form: e = r_sp - r;  I = clamp(I + ki e dt, +-IMAX),
///           only while V > 0.5 Vmin (no S); u = (r_sp kff + e kp + I) S^2, clamped to [-1, 1];
///           the same anti-windup and lock rules as roll and pitch.
class YawController {
 public:
  void set_rate_gains(const RateGains& g) { rate_.set_gains(g); }

  /// Euler yaw-rate setpoint, rad/s. Angles rad; airspeed and its minimum, m/s.
  float angle_step(float roll_rad, float pitch_rad, float roll_sp_rad, float airspeed_mps,
                   float airspeed_min_mps);

  /// Normalised yaw demand in [-1, 1]. Rates rad/s; scaler S; airspeed m/s; dt s.
  float rate_step(float rate_sp, float rate, float scaler, float airspeed_mps,
                  float airspeed_min_mps, float dt_s, bool lock_integrator) {
    if (!(std::isfinite(airspeed_mps) && std::isfinite(airspeed_min_mps))) {
      return rate_.reject_input();
    }
    // PX4's gate "airspeed > 0.5 Vmin" reads the airspeed after it was raised to at least Vmin,
    // so with Vmin > 0 it always passes.
    const float v = std::max(airspeed_mps, airspeed_min_mps);
    return rate_.update(rate_sp, rate, scaler, dt_s,
                        lock_integrator || !(v > 0.5F * airspeed_min_mps));
  }

  float rate_error() const { return rate_.rate_error(); }
  float integrator() const { return rate_.integrator(); }
  void reset_integrator() { rate_.reset_integrator(); }
  float last_output() const { return rate_.last_output(); }
  unsigned nonfinite_inputs() const { return rate_.nonfinite_inputs(); }
  unsigned nonfinite_outputs() const { return rate_.nonfinite_outputs(); }
  const YawRatePiController& rate_loop() const { return rate_; }

 private:
  float rate_sp_ = 0.0F;
  YawRatePiController rate_{};
};

}  // namespace fc
