// SPDX-License-Identifier: MIT
#pragma once
#include "shared/control/angle_time_constant.hpp"
#include "shared/control/rate_pi_controller.hpp"

namespace fc {

/// PX4 v1.10 pitch channel (ECL_PitchController): angle P loop, then the body-rate PI+FF loop.
///   angle:  theta_dot_sp = (theta_sp - theta) / FW_P_TC
///   rate:   RatePiController on q (body rate, rad/s, FRD)
/// The two stages are separate calls so an adaptive augmentation (RCAC) can act between them.
class PitchController {
 public:
  /// FW_P_TC, s; kept only if 0.1 < tc < 3 (else the previous value stays).
  void set_time_constant(float tc_s) { tc_s_ = accept_time_constant(tc_s, tc_s_); }
  float time_constant() const { return tc_s_; }
  void set_rate_gains(const RateGains& g) { rate_.set_gains(g); }

  /// Euler-angle rate setpoint, rad/s, from the angle setpoint and measurement, rad.
  /// Non-finite inputs: returns the previous setpoint (PX4).
  float angle_step(float pitch_sp_rad, float pitch_rad);
  float angle_error() const { return angle_error_; }  ///< last theta_sp - theta, rad

  /// Normalised pitch demand in [-1, 1] from the body-rate setpoint and measurement, rad/s.
  float rate_step(float rate_sp, float rate, float scaler, float dt_s, bool lock_integrator) {
    return rate_.update(rate_sp, rate, scaler, dt_s, lock_integrator);
  }
  float rate_error() const { return rate_.rate_error(); }
  float integrator() const { return rate_.integrator(); }
  void reset_integrator() { rate_.reset_integrator(); }
  const RatePiController& rate_loop() const { return rate_; }

 private:
  float tc_s_ = kAngleTcInitialS;
  float rate_sp_ = 0.0F;
  float angle_error_ = 0.0F;
  RatePiController rate_{};
};

}  // namespace fc
