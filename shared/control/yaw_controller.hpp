// SPDX-License-Identifier: MIT
#pragma once
#include "shared/control/rate_pi_controller.hpp"

namespace fc {

/// PX4 v1.10 yaw channel (ECL_YawController, COORD_METHOD_OPEN): coordinated-turn yaw rate, then
/// its own rate-loop form.
///   angle:  psi_dot_sp = tan(phi_c) cos(theta) g / max(V, Vmin),
///           phi_c = roll clamped to +-80 deg and to +-|phi_sp|; when inverted (|phi| > 90 deg)
///           the previous setpoint is kept.
///   rate:   e = r_sp - r;  I = clamp(I + ki e dt, +-IMAX), only while V > 0.5 Vmin (no S);
///           u = (r_sp kff + e kp + I) S^2, clamped to [-1, 1]; same anti-windup and lock rules.
class YawController {
 public:
  void set_rate_gains(const RateGains& g) { gains_ = g; }

  /// Euler yaw-rate setpoint, rad/s. Angles rad; airspeed and its minimum, m/s.
  float angle_step(float roll_rad, float pitch_rad, float roll_sp_rad, float airspeed_mps,
                   float airspeed_min_mps);

  /// Normalised yaw demand in [-1, 1]. Rates rad/s; scaler S; airspeed m/s; dt s.
  float rate_step(float rate_sp, float rate, float scaler, float airspeed_mps,
                  float airspeed_min_mps, float dt_s, bool lock_integrator);

  float rate_error() const { return rate_error_; }
  float integrator() const { return integrator_; }
  void reset_integrator() { integrator_ = 0.0F; }
  float last_output() const { return last_output_; }
  unsigned nonfinite_inputs() const { return nonfinite_inputs_; }
  unsigned nonfinite_outputs() const { return nonfinite_outputs_; }

 private:
  RateGains gains_{};
  float rate_sp_ = 0.0F;
  float integrator_ = 0.0F;
  float rate_error_ = 0.0F;
  float last_output_ = 0.0F;
  unsigned nonfinite_inputs_ = 0;
  unsigned nonfinite_outputs_ = 0;
};

}  // namespace fc
