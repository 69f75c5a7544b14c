// SPDX-License-Identifier: MIT
#pragma once
#include "shared/control/angle_time_constant.hpp"
#include "shared/control/rate_pi_controller.hpp"

namespace fc {

/// PX4 v1.10's roll and pitch channels (ECL_RollController, ECL_PitchController), which are the
/// same law on different signals: an angle P loop, then the body-rate PI+FF loop.
///   angle:  rate_sp = (angle_sp - angle) / tc          (tc: FW_R_TC for roll, FW_P_TC for pitch)
///   rate:   RatePiController on p (roll) or q (pitch), body rate rad/s, FRD
/// The two stages are separate calls so an adaptive augmentation (RCAC) can act between them.
class AngleChannel {
 public:
  /// Time constant, s; kept only if 0.1 < tc < 3 (else the previous value stays).
  void set_time_constant(float tc_s) { tc_s_ = accept_time_constant(tc_s, tc_s_); }
  float time_constant() const { return tc_s_; }
  void set_rate_gains(const RateGains& g) { rate_.set_gains(g); }

  /// Euler-angle rate setpoint, rad/s, from the angle setpoint and measurement, rad.
  /// Non-finite inputs: returns the previous setpoint (PX4).
  float angle_step(float angle_sp_rad, float angle_rad);
  float angle_error() const { return angle_error_; }  ///< last angle_sp - angle, rad

  /// Normalised demand in [-1, 1] from the body-rate setpoint and measurement, rad/s.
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
