// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <cmath>

namespace fc {

/// Gains of one body-rate loop, PX4 FW_xR_P / _I / _FF / _IMAX (normalised output per rad/s).
struct RateGains {
  float p = 0.0F;     ///< per rad/s
  float i = 0.0F;     ///< per rad
  float ff = 0.0F;    ///< per rad/s
  float imax = 0.0F;  ///< integrator bound, normalised output
};

/// dt above this locks the integrators (PX4: dt_micros > 500000).
inline constexpr float kIntegratorLockDtS = 0.5F;

/// Which of ECL attitude_fw's two body-rate forms a loop uses.
enum class RateLoopForm : unsigned char {
  /// roll and pitch: I += ki e dt S;  u = w_sp kff S + e kp S^2 + I
  RollPitch,
  /// yaw: I += ki e dt (no S);  u = (w_sp kff + e kp + I) S^2
  Yaw,
};

/// The body-rate PI + FF law of ECL attitude_fw, in the form of its axis (RateLoopForm, fixed at
/// compile time):
///   e = w_sp - w
///   I = clamp(I + di ki, +-IMAX)   unless locked; anti-windup on the last unclamped output
///   u as the form says, returned clamped to [-1, 1]
template <RateLoopForm kForm>
class RatePiLoop {
 public:
  void set_gains(const RateGains& g) { gains_ = g; }
  const RateGains& gains() const { return gains_; }

  /// rate_sp, rate: rad/s. scaler: airspeed scaler S. dt_s: time since the last call, s; dt > 0.5 s
  /// or a non-finite/non-positive dt locks the integrator for this step.
  /// Non-finite inputs: returns the last output clamped and changes nothing (PX4).
  /// A non-finite result resets the integrator and returns 0.
  float update(float rate_sp, float rate, float scaler, float dt_s, bool lock_integrator) {
    if (!(std::isfinite(rate_sp) && std::isfinite(rate) && std::isfinite(scaler))) {
      return reject_input();
    }
    // !(dt > 0) also catches a NaN dt.
    const bool lock = lock_integrator || !(dt_s > 0.0F) || dt_s > kIntegratorLockDtS;
    rate_error_ = rate_sp - rate;

    if (!lock && gains_.i > 0.0F) {
      float di = kForm == RateLoopForm::Yaw ? rate_error_ * dt_s : rate_error_ * dt_s * scaler;
      // Anti-windup: while the actuator is saturated, only let the integrator move toward centre.
      if (last_output_ < -1.0F) {
        di = std::max(di, 0.0F);
      } else if (last_output_ > 1.0F) {
        di = std::min(di, 0.0F);
      }
      integrator_ = std::clamp(integrator_ + di * gains_.i, -gains_.imax, gains_.imax);
    }

    // Surface effectiveness grows with dynamic pressure: FF scales with 1/V, the P term with 1/V^2.
    last_output_ =
        kForm == RateLoopForm::Yaw
            ? (rate_sp * gains_.ff + rate_error_ * gains_.p + integrator_) * scaler * scaler
            : rate_sp * gains_.ff * scaler + rate_error_ * gains_.p * scaler * scaler + integrator_;
    if (!std::isfinite(last_output_)) {
      ++nonfinite_outputs_;
      integrator_ = 0.0F;
      last_output_ = 0.0F;
    }
    return std::clamp(last_output_, -1.0F, 1.0F);
  }
  /// A caller's own input found non-finite: counted as a rejected input, the last output held.
  float reject_input() {
    ++nonfinite_inputs_;
    return std::clamp(last_output_, -1.0F, 1.0F);
  }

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

/// Roll and pitch.
using RatePiController = RatePiLoop<RateLoopForm::RollPitch>;
/// Yaw.
using YawRatePiController = RatePiLoop<RateLoopForm::Yaw>;

}  // namespace fc
