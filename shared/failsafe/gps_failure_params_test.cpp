// SPDX-License-Identifier: MIT
#include "shared/failsafe/gps_failure_params.hpp"

#include <gtest/gtest.h>

namespace {

TEST(GpsFailureParams, DefaultsAreV110sBankedGlideWithoutTermination) {
  const fc::ParamStore store{fc::kGpsFailureParams};
  const fc::GpsFailureConfigResult r = fc::load_gps_failure_config(store);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.config.roll_rad, 0.2618F, 1e-4F);  // 15 deg
  EXPECT_EQ(r.config.pitch_rad, 0.0F);
  EXPECT_EQ(r.config.thrust, 0.0F);
  EXPECT_EQ(r.config.termination_us, 0U);
  const fc::GpsFailureConfig d{};
  EXPECT_EQ(r.config.roll_rad, d.roll_rad);
}

TEST(GpsFailureParams, ValuesAreConvertedAndBoundsRefused) {
  fc::ParamStore store{fc::kGpsFailureParams};
  EXPECT_EQ(store.set("NAV_GPSF_R", 25.0F), fc::ParamError::None);
  EXPECT_EQ(store.set("NAV_GPSF_P", -5.0F), fc::ParamError::None);
  EXPECT_EQ(store.set("NAV_GPSF_TR", 0.3F), fc::ParamError::None);
  EXPECT_EQ(store.set("NAV_GPSF_LT", 3600.0F), fc::ParamError::None);
  EXPECT_NE(store.set("NAV_GPSF_R", 31.0F), fc::ParamError::None);
  EXPECT_NE(store.set("NAV_GPSF_TR", 1.5F), fc::ParamError::None);
  const fc::GpsFailureConfigResult r = fc::load_gps_failure_config(store);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.config.roll_rad, 0.4363F, 1e-4F);
  EXPECT_NEAR(r.config.pitch_rad, -0.0873F, 1e-4F);
  EXPECT_EQ(r.config.thrust, 0.3F);
  EXPECT_EQ(r.config.termination_us, 3'600'000'000U);
}

TEST(GpsFailureParams, AMissingParameterIsNamed) {
  const fc::ParamStore empty{std::span<const fc::ParamDef>{}};
  const fc::GpsFailureConfigResult r = fc::load_gps_failure_config(empty);
  EXPECT_EQ(r.error, fc::GpsFailureConfigError::MissingParam);
  EXPECT_EQ(r.param, "NAV_GPSF_LT");
}

}  // namespace
