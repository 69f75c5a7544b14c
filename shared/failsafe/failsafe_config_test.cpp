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

TEST(FailsafeConfig, EveryPx4ActionIsFlown) {
  // 3 (Land) and 4 (auto-recovery) are flown (this test refused them before each existed).
  for (const char* name : {"NAV_RCL_ACT", "NAV_DLL_ACT"}) {
    for (const auto a : {fc::LinkLossAction::Land, fc::LinkLossAction::AutoRecover}) {
      fc::ParamStore p{fc::kFailsafeParams};
      ASSERT_EQ(p.set(name, static_cast<float>(a)), fc::ParamError::None);
      ASSERT_EQ(p.set("NAV_DLL_CHSK", 1.0F), fc::ParamError::None);
      // The airfield home 1 km north of the simulators' home, 100 m above it.
      ASSERT_EQ(p.set("NAV_AH_LAT", 474067418.0F), fc::ParamError::None);
      ASSERT_EQ(p.set("NAV_AH_LON", 85455939.0F), fc::ParamError::None);
      ASSERT_EQ(p.set("NAV_AH_ALT", 100.0F), fc::ParamError::None);
      const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
      ASSERT_TRUE(r.ok()) << name << " " << r.param;
      EXPECT_EQ(std::string_view(name) == "NAV_RCL_ACT" ? r.config.rc_loss_action
                                                        : r.config.dl_loss_action,
                a);
    }
  }
  fc::ParamStore p{fc::kFailsafeParams};
  EXPECT_NE(p.set("NAV_RCL_ACT", 7.0F), fc::ParamError::None);  // beyond PX4's range
}

TEST(FailsafeConfig, AutoRecoveryParametersWithPx4Defaults) {
  fc::ParamStore p{fc::kFailsafeParams};
  const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
  ASSERT_TRUE(r.ok());
  const fc::AutoRecoveryConfig& a = r.config.recovery;
  EXPECT_FLOAT_EQ(a.rc_loiter_time_s, 120.0F);
  EXPECT_FLOAT_EQ(a.comms_hold_time_s, 120.0F);
  EXPECT_FLOAT_EQ(a.airfield_home_time_s, 120.0F);
  EXPECT_EQ(a.max_dl_losses, 2U);
  EXPECT_FALSE(a.skip_comms_hold);
  EXPECT_FLOAT_EQ(a.comms_hold.alt_m, 600.0F);  // AMSL, home at 0 m AMSL
  // The defaults are PX4's, stored as float (exact to 16 degE7 at this latitude).
  EXPECT_NEAR(p.get("NAV_DLL_CH_LAT"), -266072120.0, 16.0);
  EXPECT_NEAR(p.get("NAV_DLL_CH_LON"), 1518453890.0, 128.0);
  EXPECT_NEAR(p.get("NAV_AH_LAT"), -265847810.0, 16.0);
  EXPECT_NEAR(p.get("NAV_AH_LON"), 1518423250.0, 128.0);
}

TEST(FailsafeConfig, RecoveryPointsAreProjectedAboutHome) {
  fc::ParamStore p{fc::kFailsafeParams};
  ASSERT_EQ(p.set("NAV_DLL_ACT", 4.0F), fc::ParamError::None);
  // 0.009 deg north (1000.8 m) and 0.01 deg east (1111.9 m * cos 47.4 deg = 752.6 m) of home.
  ASSERT_EQ(p.set("NAV_DLL_CH_LAT", 474067418.0F), fc::ParamError::None);
  ASSERT_EQ(p.set("NAV_DLL_CH_LON", 85555939.0F), fc::ParamError::None);
  ASSERT_EQ(p.set("NAV_DLL_CH_ALT", 150.0F), fc::ParamError::None);
  ASSERT_EQ(p.set("NAV_AH_LAT", 473977418.0F), fc::ParamError::None);
  ASSERT_EQ(p.set("NAV_AH_LON", 85455939.0F), fc::ParamError::None);
  ASSERT_EQ(p.set("NAV_AH_ALT", 80.0F), fc::ParamError::None);
  const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
  ASSERT_TRUE(r.ok()) << r.param << ": " << fc::to_string(r.error);
  const fc::AutoRecoveryConfig& a = r.config.recovery;
  EXPECT_NEAR(a.comms_hold.ne.x(), 1000.8F, 1.0F);
  EXPECT_NEAR(a.comms_hold.ne.y(), 752.6F, 1.0F);
  EXPECT_FLOAT_EQ(a.comms_hold.alt_m, 150.0F);
  EXPECT_NEAR(a.airfield_home.ne.norm(), 0.0F, 0.5F);  // float quantum of the degE7 values
  EXPECT_FLOAT_EQ(a.airfield_home.alt_m, 80.0F);
  // A home 100 m above MSL lowers both by 100 m.
  const fc::FailsafeConfigResult high =
      fc::load_failsafe_config(p, fc::GeoFix{473977418, 85455939, 50'000});
  ASSERT_TRUE(high.ok());
  EXPECT_FLOAT_EQ(high.config.recovery.comms_hold.alt_m, 100.0F);
}

TEST(FailsafeConfig, AutoRecoveryPointsFarOrLowAreRefusedByName) {
  {
    // PX4's defaults lie at the CASA Outback Challenge's airfield, 16,000 km away.
    fc::ParamStore p{fc::kFailsafeParams};
    ASSERT_EQ(p.set("NAV_DLL_ACT", 4.0F), fc::ParamError::None);
    const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
    EXPECT_EQ(r.error, fc::FailsafeConfigError::RecoveryPointFar);
    EXPECT_EQ(r.param, "NAV_DLL_CH_LAT");
    // Skipped, the comms hold is not checked; the airfield home is.
    ASSERT_EQ(p.set("NAV_DLL_CHSK", 1.0F), fc::ParamError::None);
    const fc::FailsafeConfigResult skipped = fc::load_failsafe_config(p);
    EXPECT_EQ(skipped.error, fc::FailsafeConfigError::RecoveryPointFar);
    EXPECT_EQ(skipped.param, "NAV_AH_LAT");
    // Not flown without NAV_DLL_ACT 4: the defaults load.
    ASSERT_EQ(p.set("NAV_DLL_ACT", 2.0F), fc::ParamError::None);
    EXPECT_TRUE(fc::load_failsafe_config(p).ok());
  }
  {
    fc::ParamStore p{fc::kFailsafeParams};
    ASSERT_EQ(p.set("NAV_DLL_ACT", 4.0F), fc::ParamError::None);
    ASSERT_EQ(p.set("NAV_DLL_CH_LAT", 473977418.0F), fc::ParamError::None);
    ASSERT_EQ(p.set("NAV_DLL_CH_LON", 85455939.0F), fc::ParamError::None);
    ASSERT_EQ(p.set("NAV_DLL_CH_ALT", -10.0F), fc::ParamError::None);  // below home
    const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
    EXPECT_EQ(r.error, fc::FailsafeConfigError::RecoveryPointLow);
    EXPECT_EQ(r.param, "NAV_DLL_CH_ALT");
  }
}

TEST(FailsafeConfig, MissingParameterIsNamed) {
  fc::ParamStore p{std::span<const fc::ParamDef>(fc::kFailsafeParams.data(), 2)};
  const fc::FailsafeConfigResult r = fc::load_failsafe_config(p);
  EXPECT_EQ(r.error, fc::FailsafeConfigError::MissingParam);
  EXPECT_EQ(r.param, "NAV_RCL_ACT");
}

}  // namespace
