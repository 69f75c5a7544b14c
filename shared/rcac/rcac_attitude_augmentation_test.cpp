// SPDX-License-Identifier: MIT
// The five-channel augmentation: switches, routing of each loop's signals, alpha, logs.
#include "shared/rcac/rcac_attitude_augmentation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

fc::RcacAttitudeConfig enabled_config() {
  fc::RcacAttitudeConfig c;
  c.enabled = true;
  for (auto& ch : c.channel) {
    ch.rcac.p0 = 1.0F;
    ch.rcac.r_u = 0.001F;
    ch.rcac.rho0 = {0.0F, 0.0F, 0.0F, 0.5F};  // u = 0.5 r from the first tick: shows routing
    ch.alpha = 0.5F;
  }
  return c;
}

TEST(RcacAttitudeAugmentation, OffLeavesPidPathUnchanged) {
  fc::RcacAttitudeConfig c = enabled_config();
  c.enabled = false;  // FW_RCAC_EN = 0
  fc::RcacAttitudeAugmentation aug(c);
  const fc::AngleAugmentation a = aug.angle_step(
      {.roll = {0.1F, 0.2F}, .pitch = {0.1F, 0.2F}, .dt_s = 0.004F, .enabled = true});
  const fc::RateAugment r = aug.rate_step(
      {.p = {0.1F, 0.2F}, .q = {0.1F, 0.2F}, .r = {0.1F, 0.2F}, .dt_s = 0.004F, .enabled = true});
  EXPECT_EQ(a.u_phi, 0.0F);
  EXPECT_EQ(a.u_theta, 0.0F);
  EXPECT_EQ(r.u_p, 0.0F);
  EXPECT_EQ(r.u_q, 0.0F);
  EXPECT_EQ(r.u_r, 0.0F);
  EXPECT_EQ(aug.alpha(fc::RcacAxis::RollRate), 1.0F);
  EXPECT_EQ(fc::rcac_mix(aug.alpha(fc::RcacAxis::RollRate), 0.3F, 0.0F), 0.3F);
}

// First tick: gamma = [0, 0, 0, r], u = 0.5 r. Distinct r per channel shows which input feeds
// which channel and which output.
TEST(RcacAttitudeAugmentation, RoutesEachLoopToItsChannel) {
  fc::RcacAttitudeAugmentation aug(enabled_config());
  const fc::AngleAugmentation a = aug.angle_step(
      {.roll = {0.0F, 0.2F}, .pitch = {0.0F, 0.4F}, .dt_s = 0.004F, .enabled = true});
  EXPECT_FLOAT_EQ(a.u_phi, 0.1F);
  EXPECT_FLOAT_EQ(a.u_theta, 0.2F);
  const fc::RateAugment r = aug.rate_step(
      {.p = {0.0F, 0.6F}, .q = {0.0F, 0.8F}, .r = {0.0F, 1.0F}, .dt_s = 0.004F, .enabled = true});
  EXPECT_FLOAT_EQ(r.u_p, 0.3F);
  EXPECT_FLOAT_EQ(r.u_q, 0.4F);
  EXPECT_FLOAT_EQ(r.u_r, 0.5F);
  EXPECT_FLOAT_EQ(aug.log(fc::RcacAxis::YawRate).u, 0.5F);
  EXPECT_TRUE(aug.log(fc::RcacAxis::PitchAngle).enabled);
  EXPECT_EQ(aug.alpha(fc::RcacAxis::PitchRate), 0.5F);
  EXPECT_FLOAT_EQ(fc::rcac_mix(aug.alpha(fc::RcacAxis::PitchRate), 0.2F, r.u_q),
                  0.5F);  // 0.5 * 0.2 + 0.4
}

TEST(RcacAttitudeAugmentation, PerChannelSwitchAndApplicationSwitch) {
  fc::RcacAttitudeConfig c = enabled_config();
  c.channel[fc::index_of(fc::RcacAxis::YawRate)].enabled = false;
  fc::RcacAttitudeAugmentation aug(c);
  fc::RateAugment r = aug.rate_step(
      {.p = {0.0F, 0.6F}, .q = {0.0F, 0.8F}, .r = {0.0F, 1.0F}, .dt_s = 0.004F, .enabled = true});
  EXPECT_EQ(r.u_r, 0.0F);
  EXPECT_NE(r.u_p, 0.0F);
  EXPECT_EQ(aug.alpha(fc::RcacAxis::YawRate), 1.0F);
  r = aug.rate_step({.p = {0.0F, 0.6F},
                     .q = {0.0F, 0.8F},
                     .r = {0.0F, 1.0F},
                     .dt_s = 0.004F,
                     .enabled = false});  // e.g. landed
  EXPECT_EQ(r.u_p, 0.0F);
  EXPECT_FALSE(aug.active(fc::RcacAxis::RollRate));
}

TEST(RcacAttitudeAugmentation, RejectsBadConfigNamingTheChannel) {
  fc::RcacAttitudeAugmentation aug(enabled_config());
  fc::RcacAttitudeConfig c = enabled_config();
  c.channel[fc::index_of(fc::RcacAxis::RollRate)].alpha = 2.0F;
  fc::RcacAxis bad = fc::RcacAxis::PitchAngle;
  EXPECT_EQ(aug.configure(c, &bad), fc::RcacConfigError::Alpha);
  EXPECT_EQ(bad, fc::RcacAxis::RollRate);
  EXPECT_EQ(aug.config().channel[fc::index_of(fc::RcacAxis::RollRate)].alpha, 0.5F);
}

TEST(RcacAttitudeAugmentation, NanOnOneAxisResetsOnlyThatChannel) {
  fc::RcacAttitudeAugmentation aug(enabled_config());
  (void)aug.rate_step(
      {.p = {0.1F, 0.6F}, .q = {0.1F, 0.8F}, .r = {0.1F, 1.0F}, .dt_s = 0.004F, .enabled = true});
  const fc::RateAugment r = aug.rate_step({.p = {std::numeric_limits<float>::quiet_NaN(), 0.6F},
                                           .q = {0.1F, 0.8F},
                                           .r = {0.1F, 1.0F},
                                           .dt_s = 0.004F,
                                           .enabled = true});
  EXPECT_EQ(r.u_p, 0.0F);
  EXPECT_TRUE(std::isfinite(r.u_q));
  EXPECT_EQ(aug.log(fc::RcacAxis::RollRate).resets, 1U);
  EXPECT_EQ(aug.log(fc::RcacAxis::PitchRate).resets, 0U);
}

}  // namespace
