// SPDX-License-Identifier: MIT
#include "shared/control/angle_channel.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace {

// PX4 v1.10 defaults FW_RR_P 0.05, FW_RR_I 0.1, FW_RR_FF 0.5, FW_RR_IMAX 0.2.
const fc::RateGains kRoll{0.05F, 0.1F, 0.5F, 0.2F};
constexpr float kDt = 0.004F;

fc::AngleChannel make() {
  fc::AngleChannel c;
  c.set_time_constant(0.4F);
  c.set_rate_gains(kRoll);
  return c;
}

TEST(AngleChannelRoll, AngleLoopIsErrorOverTimeConstant) {
  fc::AngleChannel c = make();
  // (0.2 - (-0.1)) / 0.4 = 0.75 rad/s
  EXPECT_FLOAT_EQ(c.angle_step(0.2F, -0.1F), 0.75F);
  EXPECT_FLOAT_EQ(c.angle_error(), 0.3F);
}

TEST(AngleChannelRoll, TimeConstantAcceptedOnlyInsideWindow) {
  fc::AngleChannel c;
  EXPECT_FLOAT_EQ(c.time_constant(), 0.1F);  // ECL's initial value
  c.set_time_constant(0.05F);
  EXPECT_FLOAT_EQ(c.time_constant(), 0.1F);
  c.set_time_constant(0.7F);
  EXPECT_FLOAT_EQ(c.time_constant(), 0.7F);
  c.set_time_constant(3.0F);  // 0.1 < tc < 3 is strict
  EXPECT_FLOAT_EQ(c.time_constant(), 0.7F);
  c.set_time_constant(0.1F);
  EXPECT_FLOAT_EQ(c.time_constant(), 0.7F);
  // Initial tc 0.1: error 0.05 rad -> 0.5 rad/s
  fc::AngleChannel d;
  EXPECT_FLOAT_EQ(d.angle_step(0.05F, 0.0F), 0.5F);
}

TEST(AngleChannelRoll, AngleLoopKeepsSetpointOnBadInput) {
  fc::AngleChannel c = make();
  EXPECT_FLOAT_EQ(c.angle_step(0.2F, 0.0F), 0.5F);
  EXPECT_FLOAT_EQ(c.angle_step(std::nanf(""), 0.0F), 0.5F);
  EXPECT_FLOAT_EQ(c.angle_step(0.0F, INFINITY), 0.5F);
}

TEST(AngleChannelRoll, RateLoopOneStepAtTrim) {
  fc::AngleChannel c = make();
  // e = 0.4 - 0.1 = 0.3; I = 0.1 * 0.3 * 0.004 * 1 = 0.00012
  // u = 0.4*0.5*1 + 0.3*0.05*1 + 0.00012 = 0.21512
  EXPECT_NEAR(c.rate_step(0.4F, 0.1F, 1.0F, kDt, false), 0.21512F, 1e-6F);
  EXPECT_NEAR(c.integrator(), 0.00012F, 1e-8F);
  EXPECT_FLOAT_EQ(c.rate_error(), 0.3F);
}

TEST(AngleChannelRoll, RateLoopAirspeedScaling) {
  fc::AngleChannel c = make();
  // S = 1.5 (IAS at FW_AIRSPD_MIN): I = 0.1*0.3*0.004*1.5 = 0.00018
  // u = 0.4*0.5*1.5 + 0.3*0.05*2.25 + 0.00018 = 0.3 + 0.03375 + 0.00018 = 0.33393
  EXPECT_NEAR(c.rate_step(0.4F, 0.1F, 1.5F, kDt, false), 0.33393F, 1e-6F);
  EXPECT_NEAR(c.integrator(), 0.00018F, 1e-8F);
}

TEST(AngleChannelRoll, OutputClampAndAntiWindup) {
  fc::AngleChannel c = make();
  // e = 3: I = 0.1*3*0.004 = 0.0012 (last output was 0, so allowed); u = 1.5 + 0.15 + 0.0012 > 1
  EXPECT_FLOAT_EQ(c.rate_step(3.0F, 0.0F, 1.0F, kDt, false), 1.0F);
  EXPECT_NEAR(c.integrator(), 0.0012F, 1e-7F);
  EXPECT_NEAR(c.rate_loop().last_output(), 1.6512F, 1e-5F);
  // Last unclamped output > 1: an increase is refused...
  c.rate_step(3.0F, 0.0F, 1.0F, kDt, false);
  EXPECT_NEAR(c.integrator(), 0.0012F, 1e-7F);
  // ...a decrease is allowed: e = -1 -> I = 0.0012 - 0.1*1*0.004 = 0.0008
  c.rate_step(3.0F, 4.0F, 1.0F, kDt, false);
  EXPECT_NEAR(c.integrator(), 0.0008F, 1e-7F);
}

TEST(AngleChannelRoll, NegativeSaturationOnlyLetsIntegratorIncrease) {
  fc::AngleChannel c = make();
  EXPECT_FLOAT_EQ(c.rate_step(-3.0F, 0.0F, 1.0F, kDt, false), -1.0F);  // I = -0.0012
  c.rate_step(-3.0F, 0.0F, 1.0F, kDt, false);
  EXPECT_NEAR(c.integrator(), -0.0012F, 1e-7F);
  c.rate_step(-3.0F, -4.0F, 1.0F, kDt, false);  // e = +1: I = -0.0012 + 0.0004
  EXPECT_NEAR(c.integrator(), -0.0008F, 1e-7F);
}

TEST(AngleChannelRoll, IntegratorLimit) {
  fc::AngleChannel c = make();
  // dt = 0.5 s is not yet "long" (PX4: > 500000 us). e = 10: I = 0.1*10*0.5 = 0.5 -> 0.2
  // u = 0 + 10*0.05 + 0.2 = 0.7
  EXPECT_NEAR(c.rate_step(0.0F, -10.0F, 1.0F, 0.5F, false), 0.7F, 1e-6F);
  EXPECT_FLOAT_EQ(c.integrator(), 0.2F);
}

TEST(AngleChannelRoll, IntegratorLockedOnLongDtOrRequest) {
  fc::AngleChannel c = make();
  // Locked: u = P + FF only = 0.4*0.5 + 0.3*0.05 = 0.215
  EXPECT_NEAR(c.rate_step(0.4F, 0.1F, 1.0F, 0.51F, false), 0.215F, 1e-6F);
  EXPECT_EQ(c.integrator(), 0.0F);
  EXPECT_NEAR(c.rate_step(0.4F, 0.1F, 1.0F, kDt, true), 0.215F, 1e-6F);
  EXPECT_EQ(c.integrator(), 0.0F);
  c.rate_step(0.4F, 0.1F, 1.0F, 0.0F, false);
  c.rate_step(0.4F, 0.1F, 1.0F, std::nanf(""), false);
  EXPECT_EQ(c.integrator(), 0.0F);
}

TEST(AngleChannelRoll, ResetIntegrator) {
  fc::AngleChannel c = make();
  c.rate_step(0.4F, 0.1F, 1.0F, kDt, false);
  ASSERT_GT(c.integrator(), 0.0F);
  c.reset_integrator();
  EXPECT_EQ(c.integrator(), 0.0F);
}

TEST(AngleChannelRoll, BadRateInputReturnsLastOutput) {
  fc::AngleChannel c = make();
  const float u = c.rate_step(0.4F, 0.1F, 1.0F, kDt, false);
  const float i = c.integrator();
  EXPECT_FLOAT_EQ(c.rate_step(std::nanf(""), 0.1F, 1.0F, kDt, false), u);
  EXPECT_FLOAT_EQ(c.rate_step(0.4F, 0.1F, INFINITY, kDt, false), u);
  EXPECT_FLOAT_EQ(c.integrator(), i);
  EXPECT_EQ(c.rate_loop().nonfinite_inputs(), 2U);
}

TEST(AngleChannelRoll, NonFiniteOutputResetsIntegrator) {
  fc::AngleChannel c;
  c.set_rate_gains({0.05F, 0.1F, 10.0F, 0.2F});
  c.rate_step(0.4F, 0.1F, 1.0F, kDt, false);
  ASSERT_GT(c.integrator(), 0.0F);
  // FLT_MAX * 10 overflows to inf: output 0, integrator reset, fault counted.
  EXPECT_EQ(c.rate_step(FLT_MAX, 0.0F, 1.0F, kDt, false), 0.0F);
  EXPECT_EQ(c.integrator(), 0.0F);
  EXPECT_EQ(c.rate_loop().nonfinite_outputs(), 1U);
}

// The pitch channel: the same law with the pitch gains.
// PX4 v1.10 defaults FW_PR_P 0.08, FW_PR_I 0.1, FW_PR_FF 0.5, FW_PR_IMAX 0.4.
const fc::RateGains kPitch{0.08F, 0.1F, 0.5F, 0.4F};

TEST(AngleChannelPitch, AngleLoop) {
  fc::AngleChannel c;
  c.set_time_constant(0.5F);  // SITL plane FW_P_TC
  // (0.05 - 0.15) / 0.5 = -0.2 rad/s
  EXPECT_FLOAT_EQ(c.angle_step(0.05F, 0.15F), -0.2F);
  EXPECT_FLOAT_EQ(c.angle_error(), -0.1F);
}

TEST(AngleChannelPitch, RateLoopWithScaling) {
  fc::AngleChannel c;
  c.set_rate_gains(kPitch);
  // S = 15/20 = 0.75 (fast): e = -0.2 - 0.1 = -0.3; I = 0.1*(-0.3)*0.004*0.75 = -0.00009
  // u = -0.2*0.5*0.75 + (-0.3)*0.08*0.5625 - 0.00009 = -0.075 - 0.0135 - 0.00009 = -0.08859
  EXPECT_NEAR(c.rate_step(-0.2F, 0.1F, 0.75F, 0.004F, false), -0.08859F, 1e-6F);
  EXPECT_NEAR(c.integrator(), -0.00009F, 1e-8F);
}

TEST(AngleChannelPitch, IntegratorLimitIsImax) {
  fc::AngleChannel c;
  c.set_rate_gains(kPitch);
  // e = -20 over 0.5 s: I = 0.1 * -20 * 0.5 = -1 -> -0.4; u = -20*0.08 - 0.4 -> clamped -1
  EXPECT_FLOAT_EQ(c.rate_step(0.0F, 20.0F, 1.0F, 0.5F, false), -1.0F);
  EXPECT_FLOAT_EQ(c.integrator(), -0.4F);
}

}  // namespace
