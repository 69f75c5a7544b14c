// SPDX-License-Identifier: MIT
#pragma once

namespace fc {

/// Gains of one body-rate loop, PX4 FW_xR_P / _I / _FF / _IMAX (normalised output per rad/s).
struct RateGains {
  float p = 0.0F;     ///< per rad/s
  float i = 0.0F;     ///< per rad
  float ff = 0.0F;    ///< per rad/s
  float imax = 0.0F;  ///< integrator bound, normalised output
};

/// The roll/pitch body-rate law of ECL attitude_fw (both axes use the same form):
///   e = w_sp - w
///   I = clamp(I + ki e dt S, +-IMAX)   unless locked; anti-windup on the last unclamped output
///   u = w_sp kff S + e kp S^2 + I,  returned clamped to [-1, 1]
class RatePiController {
 public:
  void set_gains(const RateGains& g) { gains_ = g; }
  const RateGains& gains() const { return gains_; }

  /// rate_sp, rate: rad/s. scaler: airspeed scaler S. dt_s: time since the last call, s; dt > 0.5 s
  /// or a non-finite/non-positive dt locks the integrator for this step.
  /// Non-finite inputs: returns the last output clamped and changes nothing (PX4).
  /// A non-finite result resets the integrator and returns 0.
  float update(float rate_sp, float rate, float scaler, float dt_s, bool lock_integrator);

  void reset_integrator() { integrator_ = 0.0F; }
  float integrator() const { return integrator_; }
  float rate_error() const { return rate_error_; }    ///< last e = w_sp - w, rad/s
  float last_output() const { return last_output_; }  ///< last unclamped u
  /// Counts of rejected inputs and non-finite outputs (run-time faults, for the log).
  unsigned nonfinite_inputs() const { return nonfinite_inputs_; }
  unsigned nonfinite_outputs() const { return nonfinite_outputs_; }

 private:
  RateGains gains_{};
  float integrator_ = 0.0F;
  float rate_error_ = 0.0F;
  float last_output_ = 0.0F;
  unsigned nonfinite_inputs_ = 0;
  unsigned nonfinite_outputs_ = 0;
};

/// dt above this locks the integrators (PX4: dt_micros > 500000).
inline constexpr float kIntegratorLockDtS = 0.5F;

}  // namespace fc
