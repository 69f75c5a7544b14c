// SPDX-License-Identifier: MIT
#include "shared/control/pitch_controller.hpp"

#include <gtest/gtest.h>

namespace {

// PX4 v1.10 defaults FW_PR_P 0.08, FW_PR_I 0.1, FW_PR_FF 0.5, FW_PR_IMAX 0.4.
const fc::RateGains kPitch{0.08F, 0.1F, 0.5F, 0.4F};

TEST(PitchController, AngleLoop) {
  fc::PitchController c;
  c.set_time_constant(0.5F);  // SITL plane FW_P_TC
  // (0.05 - 0.15) / 0.5 = -0.2 rad/s
  EXPECT_FLOAT_EQ(c.angle_step(0.05F, 0.15F), -0.2F);
  EXPECT_FLOAT_EQ(c.angle_error(), -0.1F);
}

TEST(PitchController, RateLoopWithScaling) {
  fc::PitchController c;
  c.set_rate_gains(kPitch);
  // S = 15/20 = 0.75 (fast): e = -0.2 - 0.1 = -0.3; I = 0.1*(-0.3)*0.004*0.75 = -0.00009
  // u = -0.2*0.5*0.75 + (-0.3)*0.08*0.5625 - 0.00009 = -0.075 - 0.0135 - 0.00009 = -0.08859
  EXPECT_NEAR(c.rate_step(-0.2F, 0.1F, 0.75F, 0.004F, false), -0.08859F, 1e-6F);
  EXPECT_NEAR(c.integrator(), -0.00009F, 1e-8F);
}

TEST(PitchController, IntegratorLimitIsImax) {
  fc::PitchController c;
  c.set_rate_gains(kPitch);
  // e = -20 over 0.5 s: I = 0.1 * -20 * 0.5 = -1 -> -0.4; u = -20*0.08 - 0.4 -> clamped -1
  EXPECT_FLOAT_EQ(c.rate_step(0.0F, 20.0F, 1.0F, 0.5F, false), -1.0F);
  EXPECT_FLOAT_EQ(c.integrator(), -0.4F);
}

}  // namespace
