// SPDX-License-Identifier: MIT
#include "shared/failsafe/failsafe_config.hpp"

#include <gtest/gtest.h>

#include <string_view>

#include "shared/failsafe/failsafe_params.hpp"

namespace {

TEST(FailsafeConfig, Px4Defaults) {
  fc::ParamStore p{fc::kFailsafeParams};
  const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
  ASSERT_TRUE(r.ok()) << r.param;
  EXPECT_EQ(r.config.rc_loss_timeout_us, 500'000U);
  EXPECT_EQ(r.config.dl_loss_timeout_us, 10'000'000U);
  EXPECT_EQ(r.config.rc_loss_action, fc::LinkLossAction::Return);
  EXPECT_EQ(r.config.dl_loss_action, fc::LinkLossAction::Disabled);
  EXPECT_EQ(r.config.rc_fails_thr_us, 0U);
  EXPECT_EQ(r.config.rc_fails_channel, fc::kThrottleChannel);
  EXPECT_EQ(r.config.state_loss_timeout_us, 500'000U);
}

TEST(FailsafeConfig, ValuesConvert) {
  fc::ParamStore p{fc::kFailsafeParams};
  ASSERT_EQ(p.set("COM_RC_LOSS_T", 1.25F), fc::ParamError::None);
  ASSERT_EQ(p.set("COM_DL_LOSS_T", 30.0F), fc::ParamError::None);
  ASSERT_EQ(p.set("NAV_DLL_ACT", 5.0F), fc::ParamError::None);
  ASSERT_EQ(p.set("RC_MAP_FAILSAFE", 8.0F), fc::ParamError::None);
  const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.config.rc_loss_timeout_us, 1'250'000U);
  EXPECT_EQ(r.config.dl_loss_timeout_us, 30'000'000U);
  EXPECT_EQ(r.config.dl_loss_action, fc::LinkLossAction::Terminate);
  EXPECT_EQ(r.config.rc_fails_channel, 8U);
}

TEST(FailsafeConfig, ActionsNotFlownAreRejectedByName) {
  for (const char* name : {"NAV_RCL_ACT", "NAV_DLL_ACT"}) {
    // 3 (Land) is flown since the fixed-wing landing exists (this test refused it before).
    {
      fc::ParamStore p{fc::kFailsafeParams};
      ASSERT_EQ(p.set(name, 3.0F), fc::ParamError::None);
      const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
      ASSERT_TRUE(r.ok()) << name;
      EXPECT_EQ(std::string_view(name) == "NAV_RCL_ACT" ? r.config.rc_loss_action
                                                        : r.config.dl_loss_action,
                fc::LinkLossAction::Land);
    }
    for (float v : {4.0F}) {
      fc::ParamStore p{fc::kFailsafeParams};
      ASSERT_EQ(p.set(name, v), fc::ParamError::None);
      const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
      EXPECT_EQ(r.error, fc::FailsafeConfigError::ActionNotFlown);
      EXPECT_EQ(r.param, name);
    }
  }
  fc::ParamStore p{fc::kFailsafeParams};
  EXPECT_NE(p.set("NAV_RCL_ACT", 7.0F), fc::ParamError::None);  // beyond PX4's range
}

TEST(FailsafeConfig, MissingParameterIsNamed) {
  fc::ParamStore p{std::span<const fc::ParamDef>(fc::kFailsafeParams.data(), 2)};
  const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
  EXPECT_EQ(r.error, fc::FailsafeConfigError::MissingParam);
  EXPECT_EQ(r.param, "NAV_RCL_ACT");
}

}  // namespace
