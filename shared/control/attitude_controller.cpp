// SPDX-License-Identifier: MIT
#include "shared/control/attitude_controller.hpp"

#include <algorithm>
#include <cmath>

#include "shared/control/euler.hpp"

namespace fc {

namespace {

/// PX4 math::gradual: y0 below x0, y1 above x1, linear between.
float gradual(float x, float x0, float x1, float y0, float y1) {
  if (!(x1 > x0)) return x < x0 ? y0 : y1;
  if (x <= x0) return y0;
  if (x >= x1) return y1;
  return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
}

float axis_trim(const AxisTrim& t, const AirspeedLimits& l, float airspeed_mps) {
  // No airspeed-dependent part (the PX4 default): the interpolation would add exactly 0.
  if (t.delta_at_vmin == 0.0F && t.delta_at_vmax == 0.0F) return t.trim;
  return t.trim + (airspeed_mps < l.trim_mps
                       ? gradual(airspeed_mps, l.min_mps, l.trim_mps, t.delta_at_vmin, 0.0F)
                       : gradual(airspeed_mps, l.trim_mps, l.max_mps, 0.0F, t.delta_at_vmax));
}

}  // namespace

AttitudeMeasurement attitude_measurement(const VehicleState& state) {
  return attitude_measurement(state, attitude_solution(state.q_nb));
}

AttitudeMeasurement attitude_measurement(const VehicleState& state, const AttitudeSolution& att) {
  AttitudeMeasurement m;
  m.roll_rad = att.roll_rad;
  m.pitch_rad = att.pitch_rad;
  m.rates_b = state.rates_b;
  m.airspeed_ias_mps = state.airspeed_ias;
  m.airspeed_valid = state.airspeed_valid;
  m.landed = state.landed;
  return m;
}

void AttitudeController::configure(const AttitudeConfig& c) {
  config_ = c;
  roll_.set_time_constant(c.roll_tc_s);
  pitch_.set_time_constant(c.pitch_tc_s);
  roll_.set_rate_gains(c.roll);
  pitch_.set_rate_gains(c.pitch);
  yaw_.set_rate_gains(c.yaw);
}

AngleLoopOutput AttitudeController::angle_step(const AttitudeSetpoint& sp,
                                               const AttitudeMeasurement& m,
                                               const AngleAugmentation& aug) {
  AngleLoopOutput out;
  out.airspeed = airspeed_scaling(m.airspeed_ias_mps, m.airspeed_valid, config_.use_airspeed,
                                  config_.airspeed);
  // ECL order: roll, pitch, then yaw (which reads the roll setpoint).
  const float phi_dot = roll_.angle_step(sp.roll_rad, m.roll_rad);
  const float theta_dot = pitch_.angle_step(sp.pitch_rad, m.pitch_rad);
  const float psi_dot = yaw_.angle_step(m.roll_rad, m.pitch_rad, sp.roll_rad,
                                        out.airspeed.airspeed_mps, config_.airspeed.min_mps);
  out.euler_rate_sp = {phi_dot + aug.u_phi, theta_dot + aug.u_theta, psi_dot};
  out.body_rate_sp = clamp_body_rates(
      body_rates_from_euler_rates(out.euler_rate_sp, m.roll_rad, m.pitch_rad), config_.rate_limits);
  out.roll_error_rad = roll_.angle_error();
  out.pitch_error_rad = pitch_.angle_error();
  return out;
}

RateLoopOutput AttitudeController::rate_step(const Eigen::Vector3f& body_rate_sp,
                                             const AttitudeSetpoint& sp,
                                             const AttitudeMeasurement& m, float dt_s) {
  return rate_step(body_rate_sp, sp, m,
                   airspeed_scaling(m.airspeed_ias_mps, m.airspeed_valid, config_.use_airspeed,
                                    config_.airspeed),
                   dt_s);
}

RateLoopOutput AttitudeController::rate_step(const Eigen::Vector3f& body_rate_sp,
                                             const AttitudeSetpoint& sp,
                                             const AttitudeMeasurement& m,
                                             const AirspeedScaling& airspeed, float dt_s) {
  RateLoopOutput out;
  out.airspeed = airspeed;
  if (m.landed || sp.reset_integrals) reset_integrators();
  if (sp.reset_roll_integral) roll_.reset_integrator();
  const bool lock = !sp.rate_control_enabled;
  const float s = out.airspeed.scaler;
  out.pid.roll = roll_.rate_step(body_rate_sp.x(), m.rates_b.x(), s, dt_s, lock);
  out.pid.pitch = pitch_.rate_step(body_rate_sp.y(), m.rates_b.y(), s, dt_s, lock);
  out.pid.yaw = yaw_.rate_step(body_rate_sp.z(), m.rates_b.z(), s, out.airspeed.airspeed_mps,
                               config_.airspeed.min_mps, dt_s, lock);
  out.pid.throttle = std::isfinite(sp.throttle) ? std::clamp(sp.throttle, 0.0F, 1.0F) : 0.0F;
  out.rate_error = {roll_.rate_error(), pitch_.rate_error(), yaw_.rate_error()};
  out.integrator = {roll_.integrator(), pitch_.integrator(), yaw_.integrator()};
  return out;
}

ControlDemand AttitudeController::finalize(const ControlDemand& u,
                                           const AirspeedScaling& airspeed) {
  const AirspeedLimits& l = config_.airspeed;
  const float v = airspeed.airspeed_mps;
  const float trim_roll = axis_trim(config_.roll_trim, l, v);
  const float trim_pitch = axis_trim(config_.pitch_trim, l, v);
  const float trim_yaw = axis_trim(config_.yaw_trim, l, v);

  // A non-finite axis flies on its trim alone and restarts its integrator (PX4 fw_att_control).
  ControlDemand out;
  const bool roll_ok = std::isfinite(u.roll);
  const bool pitch_ok = std::isfinite(u.pitch);
  const bool yaw_ok = std::isfinite(u.yaw);
  if (!roll_ok) roll_.reset_integrator();
  if (!pitch_ok) pitch_.reset_integrator();
  if (!yaw_ok) yaw_.reset_integrator();
  nonfinite_final_ += static_cast<std::uint32_t>(!roll_ok) + static_cast<std::uint32_t>(!pitch_ok) +
                      static_cast<std::uint32_t>(!yaw_ok);
  out.roll = roll_ok ? u.roll + trim_roll : trim_roll;
  out.pitch = pitch_ok ? u.pitch + trim_pitch : trim_pitch;
  out.yaw = yaw_ok ? u.yaw + trim_yaw : trim_yaw;
  // Adverse-yaw compensation from the roll demand.
  if (roll_ok) out.yaw += config_.roll_to_yaw_ff * std::clamp(u.roll, -1.0F, 1.0F);
  out.throttle = std::isfinite(u.throttle) ? std::clamp(u.throttle, 0.0F, 1.0F) : 0.0F;
  return out;
}

ControlDemand AttitudeController::update(const AttitudeSetpoint& sp, const AttitudeMeasurement& m,
                                         float dt_s) {
  const AngleLoopOutput a = angle_step(sp, m);
  const RateLoopOutput r = rate_step(a.body_rate_sp, sp, m, a.airspeed, dt_s);
  return finalize(r.pid, a.airspeed);
}

void AttitudeController::reset_integrators() {
  roll_.reset_integrator();
  pitch_.reset_integrator();
  yaw_.reset_integrator();
}

AttitudeFaultCounts AttitudeController::faults() const {
  AttitudeFaultCounts f;
  f.nonfinite_inputs = roll_.rate_loop().nonfinite_inputs() +
                       pitch_.rate_loop().nonfinite_inputs() + yaw_.nonfinite_inputs();
  f.nonfinite_outputs = roll_.rate_loop().nonfinite_outputs() +
                        pitch_.rate_loop().nonfinite_outputs() + yaw_.nonfinite_outputs() +
                        nonfinite_final_;
  return f;
}

}  // namespace fc
