// SPDX-License-Identifier: MIT
#include "shared/control/attitude_params.hpp"

#include <gtest/gtest.h>

namespace {

constexpr float kDeg = 0.017453292F;
constexpr auto kTable = fc::join_param_tables(fc::kAttitudeParams, fc::kAttitudeModeParams);

TEST(AttitudeParams, V110Defaults) {
  const fc::ParamStore store(kTable);
  EXPECT_FLOAT_EQ(store.get("FW_R_TC"), 0.4F);
  EXPECT_FLOAT_EQ(store.get("FW_PR_P"), 0.08F);
  EXPECT_FLOAT_EQ(store.get("FW_PR_IMAX"), 0.4F);
  EXPECT_FLOAT_EQ(store.get("FW_YR_FF"), 0.3F);
  EXPECT_FLOAT_EQ(store.get("FW_R_RMAX"), 70.0F);
  EXPECT_FLOAT_EQ(store.get("FW_Y_RMAX"), 50.0F);
  EXPECT_FLOAT_EQ(store.get("FW_AIRSPD_MIN"), 10.0F);
  EXPECT_FLOAT_EQ(store.get("FW_AIRSPD_TRIM"), 15.0F);
  EXPECT_FLOAT_EQ(store.get("FW_AIRSPD_MAX"), 20.0F);
  EXPECT_FLOAT_EQ(store.get("FW_MAN_R_MAX"), 45.0F);
}

TEST(AttitudeParams, LoaderConvertsToSiAndRadians) {
  fc::ParamStore store(kTable);
  // SITL plane overrides (1030_plane) plus a few rate limits.
  const std::array<fc::ParamAssignment, 7> sitl{{{"FW_R_TC", 0.7F},
                                                 {"FW_RR_P", 0.22F},
                                                 {"FW_RR_FF", 0.2F},
                                                 {"FW_P_RMAX_NEG", 45.0F},
                                                 {"FW_Y_RMAX", 30.0F},
                                                 {"FW_MAN_P_MAX", 30.0F},
                                                 {"FW_ARSP_MODE", 1.0F}}};
  ASSERT_EQ(store.set_all(sitl).error, fc::ParamError::None);
  const fc::AttitudeConfigResult r = fc::attitude_config(store);
  ASSERT_EQ(r.error, fc::AttitudeConfigError::None);
  EXPECT_FLOAT_EQ(r.config.roll_tc_s, 0.7F);
  EXPECT_FLOAT_EQ(r.config.roll.p, 0.22F);
  EXPECT_FLOAT_EQ(r.config.roll.ff, 0.2F);
  EXPECT_FLOAT_EQ(r.config.roll.i, 0.1F);
  EXPECT_NEAR(r.config.rate_limits.roll_max, 1.2217305F, 1e-6F);        // 70 deg/s
  EXPECT_NEAR(r.config.rate_limits.pitch_max_down, 0.7853982F, 1e-6F);  // 45 deg/s
  EXPECT_NEAR(r.config.rate_limits.yaw_max, 0.5235988F, 1e-6F);         // 30 deg/s
  EXPECT_NEAR(r.config.man_pitch_max_rad, 30 * kDeg, 1e-6F);
  EXPECT_FALSE(r.config.use_airspeed);
}

TEST(AttitudeParams, DefaultStoreGivesDefaultConfig) {
  const fc::ParamStore store(kTable);
  const fc::AttitudeConfigResult r = fc::attitude_config(store);
  const fc::AttitudeConfig d;
  ASSERT_EQ(r.error, fc::AttitudeConfigError::None);
  EXPECT_FLOAT_EQ(r.config.pitch.p, d.pitch.p);
  EXPECT_FLOAT_EQ(r.config.yaw.imax, d.yaw.imax);
  EXPECT_NEAR(r.config.rate_limits.pitch_max_up, d.rate_limits.pitch_max_up, 1e-6F);
  EXPECT_TRUE(r.config.use_airspeed);
}

TEST(AttitudeParams, BoundsRejectOutOfRange) {
  fc::ParamStore store(kTable);
  EXPECT_EQ(store.set("FW_R_TC", 3.0F), fc::ParamError::OutOfRange);  // law needs tc < 3
  EXPECT_EQ(store.set("FW_R_TC", 0.05F), fc::ParamError::OutOfRange);
  EXPECT_EQ(store.set("FW_RR_P", -0.1F), fc::ParamError::OutOfRange);
  EXPECT_EQ(store.set("FW_ARSP_MODE", 0.5F), fc::ParamError::NotInteger);
  EXPECT_EQ(store.set("FW_R_TC", 0.3F), fc::ParamError::None);  // the HIL easystar value
}

TEST(AttitudeParams, AirspeedOrderIsChecked) {
  fc::ParamStore store(kTable);
  ASSERT_EQ(store.set("FW_AIRSPD_MIN", 16.0F), fc::ParamError::None);  // above trim 15
  const fc::AttitudeConfigResult r = fc::attitude_config(store);
  EXPECT_EQ(r.error, fc::AttitudeConfigError::AirspeedOrder);
  EXPECT_EQ(r.offending_name, "FW_AIRSPD_TRIM");
  EXPECT_FLOAT_EQ(r.config.airspeed.min_mps, 10.0F);                   // defaults on error
  ASSERT_EQ(store.set("FW_AIRSPD_MAX", 16.0F), fc::ParamError::None);  // min == max
  EXPECT_EQ(fc::attitude_config(store).offending_name, "FW_AIRSPD_MAX");
}

TEST(AttitudeParams, MissingParameterNamed) {
  const fc::ParamStore store(fc::kAttitudeParams);  // mode table left out
  const fc::AttitudeConfigResult r = fc::attitude_config(store);
  EXPECT_EQ(r.error, fc::AttitudeConfigError::MissingParam);
  EXPECT_EQ(r.offending_name, "FW_MAN_R_MAX");
  EXPECT_FALSE(fc::to_string(r.error).empty());
}

}  // namespace
