// SPDX-License-Identifier: MIT
#include "shared/control/attitude_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

constexpr float kDt = 0.004F;  // 250 Hz
constexpr float kDeg = 0.017453292F;

fc::AttitudeMeasurement level_at(float ias) {
  fc::AttitudeMeasurement m;
  m.airspeed_ias_mps = ias;
  m.airspeed_valid = true;
  m.landed = false;
  return m;
}

TEST(AttitudeController, DefaultsArePx4V110) {
  const fc::AttitudeConfig c;
  EXPECT_FLOAT_EQ(c.roll_tc_s, 0.4F);
  EXPECT_FLOAT_EQ(c.pitch.p, 0.08F);
  EXPECT_NEAR(c.rate_limits.roll_max, 70 * kDeg, 1e-6F);
  EXPECT_NEAR(c.rate_limits.yaw_max, 50 * kDeg, 1e-6F);
  EXPECT_FLOAT_EQ(c.airspeed.trim_mps, 15.0F);
}

TEST(AttitudeController, OneTickFromLevel) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  sp.roll_rad = 0.2F;
  sp.pitch_rad = 0.1F;
  sp.throttle = 0.6F;
  const fc::AttitudeMeasurement m = level_at(15.0F);
  // Angle: phi_dot = 0.2/0.4 = 0.5, theta_dot = 0.1/0.4 = 0.25, psi_dot = 0 (roll 0 -> phi_c 0).
  // Jacobian at phi = theta = 0 is the identity.
  const fc::AngleLoopOutput a = ctl.angle_step(sp, m);
  EXPECT_FLOAT_EQ(a.euler_rate_sp.x(), 0.5F);
  EXPECT_FLOAT_EQ(a.euler_rate_sp.y(), 0.25F);
  EXPECT_FLOAT_EQ(a.body_rate_sp.x(), 0.5F);
  EXPECT_FLOAT_EQ(a.body_rate_sp.y(), 0.25F);
  EXPECT_FLOAT_EQ(a.body_rate_sp.z(), 0.0F);
  EXPECT_FLOAT_EQ(a.roll_error_rad, 0.2F);
  EXPECT_FLOAT_EQ(a.pitch_error_rad, 0.1F);
  EXPECT_FLOAT_EQ(a.airspeed.scaler, 1.0F);
  // Rate, S = 1: roll  u = 0.5*0.5 + 0.5*0.05 + 0.1*0.5*0.004 = 0.2752
  //              pitch u = 0.25*0.5 + 0.25*0.08 + 0.1*0.25*0.004 = 0.1451
  const fc::RateLoopOutput r = ctl.rate_step(a.body_rate_sp, sp, m, kDt);
  EXPECT_NEAR(r.pid.roll, 0.2752F, 1e-6F);
  EXPECT_NEAR(r.pid.pitch, 0.1451F, 1e-6F);
  EXPECT_NEAR(r.pid.yaw, 0.0F, 1e-7F);
  EXPECT_FLOAT_EQ(r.pid.throttle, 0.6F);
  EXPECT_FLOAT_EQ(r.rate_error.x(), 0.5F);
  EXPECT_NEAR(r.integrator.x(), 0.0002F, 1e-8F);
  // update() is the same chain: a fresh controller gives the same demand.
  fc::AttitudeController ctl2;
  const fc::ControlDemand u = ctl2.update(sp, m, kDt);
  EXPECT_NEAR(u.roll, 0.2752F, 1e-6F);
  EXPECT_NEAR(u.pitch, 0.1451F, 1e-6F);
}

TEST(AttitudeController, CoordinatedTurnGoesThroughJacobian) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  sp.roll_rad = 30 * kDeg;
  fc::AttitudeMeasurement m = level_at(15.0F);
  m.roll_rad = 30 * kDeg;
  // phi_dot = 0, theta_dot = 0, psi_dot = tan30 g / 15 = 0.577350*9.80665/15 = 0.377454
  // p = -sin0 psi_dot = 0; q = cos0 sin30 psi_dot = 0.188727; r = cos30 cos0 psi_dot = 0.326884
  const fc::AngleLoopOutput a = ctl.angle_step(sp, m);
  EXPECT_NEAR(a.euler_rate_sp.z(), 0.377454F, 1e-5F);
  EXPECT_NEAR(a.body_rate_sp.x(), 0.0F, 1e-6F);
  EXPECT_NEAR(a.body_rate_sp.y(), 0.188727F, 1e-5F);
  EXPECT_NEAR(a.body_rate_sp.z(), 0.326884F, 1e-5F);
}

TEST(AttitudeController, BodyRateLimits) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  sp.roll_rad = 1.0F;    // 1.0/0.4 = 2.5 rad/s > 70 deg/s
  sp.pitch_rad = -0.6F;  // -1.5 rad/s < -60 deg/s
  const fc::AngleLoopOutput a = ctl.angle_step(sp, level_at(15.0F));
  EXPECT_FLOAT_EQ(a.euler_rate_sp.x(), 2.5F);  // Euler rates are not limited
  EXPECT_NEAR(a.body_rate_sp.x(), 70 * kDeg, 1e-6F);
  EXPECT_NEAR(a.body_rate_sp.y(), -60 * kDeg, 1e-6F);
}

TEST(AttitudeController, AngleAugmentationAddsBeforeJacobianAndLimits) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  sp.pitch_rad = 0.1F;
  // theta_dot = 0.25 + u_theta 0.05 = 0.3; phi_dot = 0 + u_phi -0.1; level: body = Euler
  const fc::AngleLoopOutput a = ctl.angle_step(sp, level_at(15.0F), {-0.1F, 0.05F});
  EXPECT_FLOAT_EQ(a.body_rate_sp.y(), 0.3F);
  EXPECT_FLOAT_EQ(a.body_rate_sp.x(), -0.1F);
  EXPECT_FLOAT_EQ(a.pitch_error_rad, 0.1F);  // the error is the PID's, not the augmented one
  const fc::AngleLoopOutput b = ctl.angle_step(sp, level_at(15.0F), {5.0F, 0.0F});
  EXPECT_NEAR(b.body_rate_sp.x(), 70 * kDeg, 1e-6F);
}

TEST(AttitudeController, AirspeedScalingReachesTheRateLoops) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  fc::AttitudeMeasurement m = level_at(10.0F);  // S = 1.5
  m.rates_b = {-0.1F, 0.0F, 0.0F};
  // roll: e = 0.1: u = 0 + 0.1*0.05*2.25 + 0.1*0.1*0.004*1.5 = 0.01125 + 0.00006 = 0.01131
  const fc::RateLoopOutput r = ctl.rate_step({0.0F, 0.0F, 0.0F}, sp, m, kDt);
  EXPECT_NEAR(r.pid.roll, 0.01131F, 1e-7F);
  EXPECT_FLOAT_EQ(r.airspeed.scaler, 1.5F);
  // Airspeed invalid -> S = 1: u = 0.1*0.05 + 0.1*0.1*0.004 = 0.005 + 0.00004 (+ previous I
  // 0.00006)
  m.airspeed_valid = false;
  const fc::RateLoopOutput r2 = ctl.rate_step({0.0F, 0.0F, 0.0F}, sp, m, kDt);
  EXPECT_NEAR(r2.pid.roll, 0.0051F, 1e-7F);
}

TEST(AttitudeController, LandedAndResetFlagRestartIntegrators) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  fc::AttitudeMeasurement m = level_at(15.0F);
  const Eigen::Vector3f w_sp{0.5F, 0.25F, 0.1F};
  for (int i = 0; i < 100; ++i) ctl.rate_step(w_sp, sp, m, kDt);
  // 100 steps: roll I = 100 * 0.1*0.5*0.004 = 0.02
  EXPECT_NEAR(ctl.roll().integrator(), 0.02F, 1e-6F);
  m.landed = true;
  const fc::RateLoopOutput r = ctl.rate_step(w_sp, sp, m, kDt);
  // Reset first, then one step: 0.0002
  EXPECT_NEAR(r.integrator.x(), 0.0002F, 1e-8F);
  m.landed = false;
  for (int i = 0; i < 10; ++i) ctl.rate_step(w_sp, sp, m, kDt);
  sp.reset_integrals = true;
  EXPECT_NEAR(ctl.rate_step(w_sp, sp, m, kDt).integrator.y(), 0.1F * 0.25F * kDt, 1e-8F);
}

TEST(AttitudeController, RollResetClearsOnlyTheRollIntegrator) {
  // PX4 fw_att_control: roll_reset_integral resets the roll integrator alone; then this step
  // integrates again: roll I = FW_RR_I * e * dt * S (S = 1 at 15 m/s), pitch I keeps growing.
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  const Eigen::Vector3f w_sp(0.25F, 0.25F, 0.0F);
  for (int i = 0; i < 10; ++i) ctl.rate_step(w_sp, sp, level_at(15.0F), kDt);
  const float pitch_before = ctl.pitch().integrator();
  ASSERT_GT(ctl.roll().integrator(), 0.1F * 0.25F * kDt * 5.0F);
  sp.reset_roll_integral = true;
  const fc::RateLoopOutput r = ctl.rate_step(w_sp, sp, level_at(15.0F), kDt);
  EXPECT_NEAR(r.integrator.x(), 0.1F * 0.25F * kDt, 1e-8F);
  EXPECT_NEAR(r.integrator.y(), pitch_before + 0.1F * 0.25F * kDt, 1e-7F);
}

TEST(AttitudeController, RateControlDisabledLocksIntegrators) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  sp.rate_control_enabled = false;
  const fc::RateLoopOutput r = ctl.rate_step({0.5F, 0.5F, 0.5F}, sp, level_at(15.0F), kDt);
  EXPECT_EQ(r.integrator, Eigen::Vector3f::Zero());
  // Outputs are P + FF alone: roll 0.5*0.5 + 0.5*0.05 = 0.275
  EXPECT_NEAR(r.pid.roll, 0.275F, 1e-6F);
}

TEST(AttitudeController, TrimsInterpolatedWithAirspeed) {
  fc::AttitudeConfig c;
  c.pitch_trim = {0.05F, 0.1F, -0.04F};  // TRIM_PITCH, FW_DTRIM_P_VMIN, FW_DTRIM_P_VMAX
  fc::AttitudeController ctl(c);
  const fc::ControlDemand zero{};
  // V 12.5, halfway from min 10 to trim 15: 0.05 + 0.1 * 0.5 = 0.1
  EXPECT_NEAR(ctl.finalize(zero, {12.5F, 1.2F}).pitch, 0.1F, 1e-6F);
  EXPECT_NEAR(ctl.finalize(zero, {8.0F, 1.5F}).pitch, 0.15F, 1e-6F);  // below min: full increment
  EXPECT_NEAR(ctl.finalize(zero, {15.0F, 1.0F}).pitch, 0.05F, 1e-6F);
  EXPECT_NEAR(ctl.finalize(zero, {17.5F, 0.857F}).pitch, 0.03F, 1e-6F);  // 0.05 - 0.04*0.5
  EXPECT_NEAR(ctl.finalize(zero, {25.0F, 0.75F}).pitch, 0.01F, 1e-6F);
  EXPECT_NEAR(ctl.finalize({0.0F, 0.2F, 0.0F, 0.0F}, {15.0F, 1.0F}).pitch, 0.25F, 1e-6F);
}

TEST(AttitudeController, RollToYawFeedForward) {
  fc::AttitudeConfig c;
  c.roll_to_yaw_ff = 0.5F;
  c.yaw_trim.trim = 0.01F;
  fc::AttitudeController ctl(c);
  // yaw = 0.1 + 0.01 + 0.5 * 0.4 = 0.31; roll demand 2 is clamped to 1 first: 0.1 + 0.01 + 0.5
  EXPECT_NEAR(ctl.finalize({0.4F, 0.0F, 0.1F, 0.0F}, {15.0F, 1.0F}).yaw, 0.31F, 1e-6F);
  EXPECT_NEAR(ctl.finalize({2.0F, 0.0F, 0.1F, 0.0F}, {15.0F, 1.0F}).yaw, 0.61F, 1e-6F);
}

TEST(AttitudeController, NonFiniteDemandFliesOnTrimAndResetsIntegrator) {
  fc::AttitudeConfig c;
  c.pitch_trim.trim = 0.02F;
  fc::AttitudeController ctl(c);
  fc::AttitudeSetpoint sp;
  const fc::AttitudeMeasurement m = level_at(15.0F);
  for (int i = 0; i < 10; ++i) ctl.rate_step({0.0F, 0.5F, 0.0F}, sp, m, kDt);
  ASSERT_GT(ctl.pitch().integrator(), 0.0F);
  // e.g. alpha * PID + u_omega with a NaN from the adaptive term
  const fc::ControlDemand out =
      ctl.finalize({0.1F, std::nanf(""), 0.0F, std::nanf("")}, {15.0F, 1.0F});
  EXPECT_FLOAT_EQ(out.pitch, 0.02F);
  EXPECT_FLOAT_EQ(out.roll, 0.1F);
  EXPECT_FLOAT_EQ(out.throttle, 0.0F);
  EXPECT_EQ(ctl.pitch().integrator(), 0.0F);
  EXPECT_EQ(ctl.faults().nonfinite_outputs, 1U);
}

TEST(AttitudeController, BadMeasurementKeepsLastOutputsAndCounts) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  sp.roll_rad = 0.2F;
  fc::AttitudeMeasurement m = level_at(15.0F);
  const fc::ControlDemand u0 = ctl.update(sp, m, kDt);
  m.rates_b.x() = std::nanf("");
  const fc::ControlDemand u1 = ctl.update(sp, m, kDt);
  EXPECT_FLOAT_EQ(u1.roll, u0.roll);
  EXPECT_EQ(ctl.faults().nonfinite_inputs, 1U);
}

TEST(AttitudeController, MeasurementFromVehicleState) {
  fc::VehicleState s;
  s.q_nb = Eigen::Quaternionf(Eigen::AngleAxisf(0.3F, Eigen::Vector3f::UnitZ()) *
                              Eigen::AngleAxisf(-0.2F, Eigen::Vector3f::UnitY()) *
                              Eigen::AngleAxisf(0.1F, Eigen::Vector3f::UnitX()));
  s.rates_b = {0.1F, 0.2F, 0.3F};
  s.airspeed_ias = 14.0F;
  s.airspeed_valid = true;
  s.landed = false;
  const fc::AttitudeMeasurement m = fc::attitude_measurement(s);
  EXPECT_NEAR(m.roll_rad, 0.1F, 1e-6F);
  EXPECT_NEAR(m.pitch_rad, -0.2F, 1e-6F);
  EXPECT_FLOAT_EQ(m.rates_b.z(), 0.3F);
  EXPECT_FLOAT_EQ(m.airspeed_ias_mps, 14.0F);
  EXPECT_FALSE(m.landed);
}

/// Roll angle on a linear plant: the aileron sets the roll acceleration through a first-order
/// rate response  tau p_dot = b u - p  with b = 1/FW_RR_FF = 2 rad/s (so FF alone would track the
/// rate setpoint) and tau = 0.02 s, phi_dot = p. With the inner loop much faster than the angle
/// loop, phi/phi_sp ~ 1/(tc s + 1): phi(tc) = 63.2 % of the step, phi(4 tc) = 98.2 %.
/// Tolerance: the inner loop (P adds 10 % gain, tau' = tau/1.1 = 0.018 s) moves the 63 % crossing
/// by a few percent of tc; we allow +-10 % and no more than 2 % overshoot.
struct StepResult {
  float t63_s = -1.0F;
  float final_frac = 0.0F;
  float peak_frac = 0.0F;
};

StepResult roll_step(float tc) {
  fc::AttitudeConfig c;
  c.roll_tc_s = tc;
  fc::AttitudeController ctl(c);
  fc::AttitudeSetpoint sp;
  sp.roll_rad = 0.2F;
  fc::AttitudeMeasurement m = level_at(15.0F);
  constexpr float kB = 2.0F, kTau = 0.02F;
  constexpr int kSub = 8;  // plant integrated at 2 kHz
  StepResult r;
  float t = 0.0F;
  const int steps = static_cast<int>(std::lround(5.0F * tc / kDt));
  for (int k = 0; k < steps; ++k) {
    const float u = ctl.update(sp, m, kDt).roll;
    for (int j = 0; j < kSub; ++j) {
      const float h = kDt / kSub;
      m.rates_b.x() += h * (kB * u - m.rates_b.x()) / kTau;
      m.roll_rad += h * m.rates_b.x();
    }
    t += kDt;
    const float frac = m.roll_rad / sp.roll_rad;
    if (r.t63_s < 0.0F && frac >= 0.632F) r.t63_s = t;
    r.peak_frac = std::max(r.peak_frac, frac);
    if (k == static_cast<int>(std::lround(4.0F * tc / kDt)) - 1) r.final_frac = frac;
  }
  return r;
}

TEST(AttitudeClosedLoop, RollStepSettlesAsTimeConstantPredicts) {
  for (const float tc : {0.4F, 0.7F}) {  // v1.10 default and the SITL plane
    const StepResult r = roll_step(tc);
    std::printf("roll step, tc %.2f s: t63 %.3f s, phi(4 tc) %.3f of step, peak %.3f\n",
                static_cast<double>(tc), static_cast<double>(r.t63_s),
                static_cast<double>(r.final_frac), static_cast<double>(r.peak_frac));
    EXPECT_NEAR(r.t63_s, tc, 0.1F * tc) << "tc " << tc;
    EXPECT_NEAR(r.final_frac, 0.982F, 0.02F) << "tc " << tc;
    EXPECT_LT(r.peak_frac, 1.02F) << "tc " << tc;
  }
}

}  // namespace
