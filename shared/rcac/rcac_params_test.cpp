// SPDX-License-Identifier: MIT
// Parameter table (names, the paper's defaults) and the loader's validation.
#include "shared/rcac/rcac_params.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>

#include "shared/params/param_store.hpp"
#include "shared/rcac/rcac_attitude_augmentation.hpp"
#include "shared/rcac/rcac_config_loader.hpp"

namespace {

float default_of(std::string_view name) {
  for (const fc::ParamDef& d : fc::kRcacParams) {
    if (d.name == name) return d.default_value;
  }
  ADD_FAILURE() << "no parameter " << name;
  return 0.0F;
}

// The paper's table: angle loops P0 = 1, R_u = 0.001; rate loops P0 = 1e-4, R_u = 0.1; alpha 1.
TEST(RcacParams, DefaultsAreThePapers) {
  for (std::string_view c : {"PTCH", "ROLL"}) {
    const std::string p = std::string("FW_RCAC_") + std::string(c);
    EXPECT_EQ(default_of(p + "_P0"), 1.0F) << c;
    EXPECT_EQ(default_of(p + "_RU"), 0.001F) << c;
  }
  for (std::string_view c : {"PR", "RR", "YR"}) {
    const std::string p = std::string("FW_RCAC_") + std::string(c);
    EXPECT_EQ(default_of(p + "_P0"), 1e-4F) << c;
    EXPECT_EQ(default_of(p + "_RU"), 0.1F) << c;
  }
  for (std::string_view c : {"PR", "RR", "YR"}) {
    EXPECT_EQ(default_of(std::string("FW_RCAC_") + std::string(c) + "_ALF"), 1.0F) << c;
  }
  for (std::string_view c : {"PTCH", "ROLL", "PR", "RR", "YR"}) {
    const std::string p = std::string("FW_RCAC_") + std::string(c);
    EXPECT_EQ(default_of(p + "_RE"), 1.0F) << c;
    EXPECT_EQ(default_of(p + "_LAM"), 1.0F) << c;
    EXPECT_EQ(default_of(p + "_SIG"), -1.0F) << c;
    EXPECT_EQ(default_of(p + "_TRM"), 15.0F) << c;
  }
  EXPECT_EQ(default_of("FW_RCAC_EN"), 0.0F);  // PX4 PID unchanged until enabled
  EXPECT_EQ(fc::kRcacParams.size(), 49U);
}

// The paper's angle-loop equations add u with no alpha: no parameter for it may exist.
TEST(RcacParams, AngleLoopsHaveNoAlpha) {
  const fc::ParamStore store(fc::kRcacParams);
  EXPECT_FALSE(store.find("FW_RCAC_PTCH_ALF").has_value());
  EXPECT_FALSE(store.find("FW_RCAC_ROLL_ALF").has_value());
  EXPECT_TRUE(store.find("FW_RCAC_PR_ALF").has_value());
  fc::RcacAttitudeConfig cfg;
  ASSERT_TRUE(fc::load_rcac_config(store, cfg).ok);
  EXPECT_EQ(cfg.channel[fc::index_of(fc::RcacAxis::RollAngle)].alpha, 1.0F);
  fc::RcacAttitudeAugmentation aug(cfg);
  EXPECT_EQ(aug.alpha(fc::RcacAxis::PitchAngle), 1.0F);
}

TEST(RcacParams, LoaderBuildsConfigFromDefaults) {
  fc::ParamStore store(fc::kRcacParams);
  fc::RcacAttitudeConfig cfg;
  const fc::RcacLoadResult res = fc::load_rcac_config(store, cfg);
  ASSERT_TRUE(res.ok) << res.param << ": " << res.reason;
  EXPECT_FALSE(cfg.enabled);
  const auto& pitch_angle = cfg.channel[fc::index_of(fc::RcacAxis::PitchAngle)];
  EXPECT_EQ(pitch_angle.rcac.p0, 1.0F);
  EXPECT_EQ(pitch_angle.rcac.r_u, 0.001F);
  EXPECT_TRUE(pitch_angle.enabled);
  const auto& yaw_rate = cfg.channel[fc::index_of(fc::RcacAxis::YawRate)];
  EXPECT_EQ(yaw_rate.rcac.p0, 1e-4F);
  EXPECT_EQ(yaw_rate.rcac.r_u, 0.1F);
  EXPECT_EQ(yaw_rate.rcac.sigma, -1);
  EXPECT_EQ(yaw_rate.rcac.terms, fc::kRcacAllTerms);
  EXPECT_EQ(yaw_rate.alpha, 1.0F);
}

TEST(RcacParams, LoaderReadsChangedValues) {
  fc::ParamStore store(fc::kRcacParams);
  ASSERT_EQ(store.set("FW_RCAC_EN", 1.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_RCAC_RR_ALF", 0.5F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_RCAC_RR_TRM", 3.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_RCAC_ROLL_SW", 0.0F), fc::ParamError::None);
  fc::RcacAttitudeConfig cfg;
  ASSERT_TRUE(fc::load_rcac_config(store, cfg).ok);
  EXPECT_TRUE(cfg.enabled);
  EXPECT_EQ(cfg.channel[fc::index_of(fc::RcacAxis::RollRate)].alpha, 0.5F);
  EXPECT_EQ(cfg.channel[fc::index_of(fc::RcacAxis::RollRate)].rcac.terms, fc::kRcacPiTerms);
  EXPECT_FALSE(cfg.channel[fc::index_of(fc::RcacAxis::RollAngle)].enabled);
}

TEST(RcacParams, LoaderNamesTheBadParameterAndChangesNothing) {
  fc::ParamStore store(fc::kRcacParams);
  ASSERT_EQ(store.set("FW_RCAC_PR_SIG", 0.0F), fc::ParamError::None);  // in range, not valid
  fc::RcacAttitudeConfig cfg;
  cfg.enabled = true;  // sentinel: must survive the failed load
  fc::RcacLoadResult res = fc::load_rcac_config(store, cfg);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.param, "FW_RCAC_PR_SIG");
  EXPECT_EQ(res.reason, "sigma must be -1 or +1");
  EXPECT_TRUE(cfg.enabled);

  ASSERT_EQ(store.set("FW_RCAC_PR_SIG", 1.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_RCAC_YR_UMX", 0.0F), fc::ParamError::None);
  res = fc::load_rcac_config(store, cfg);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.param, "FW_RCAC_YR_UMX");
}

TEST(RcacParams, LoaderNamesAMissingParameter) {
  // A store built from a table without the yaw-rate entries.
  static constexpr auto kPartial = [] {
    std::array<fc::ParamDef, 39> t{};
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = fc::kRcacParams[i];
    return t;
  }();
  fc::ParamStore store(kPartial);
  fc::RcacAttitudeConfig cfg;
  const fc::RcacLoadResult res = fc::load_rcac_config(store, cfg);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.param, "FW_RCAC_YR_SW");
  EXPECT_EQ(res.reason, "missing from the parameter store");
}

}  // namespace
