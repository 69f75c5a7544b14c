// SPDX-License-Identifier: MIT
#include "shared/failure/failure_config.hpp"

#include <gtest/gtest.h>

#include "shared/failure/failure_params.hpp"

namespace {

TEST(FailureConfig, DefaultsConvertToTheDocumentedIntegers) {
  fc::ParamStore store(fc::kFailureParams);
  const fc::FailureConfigResult r = fc::load_failure_config(store);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.config.enabled);
  EXPECT_EQ(r.config.p_loop_ppm, 300'000U);
  EXPECT_EQ(r.config.p_ground_ppm, 400'000U);
  EXPECT_EQ(r.config.max_order, 3U);
  // The defaults are the "physical" profile (0.5 Hz; they were 1 Hz and lock-in-place everywhere
  // before the effects existed): ailerons random, elevator hold, throttle off, rudder hard-over.
  EXPECT_EQ(r.config.step_period_us, 2'000'000U);
  EXPECT_EQ(r.config.rc_channel, 8U);
  EXPECT_EQ(r.config.rc_threshold_us, 1500U);
  const std::array<fc::FailureEffect, 5> physical{
      fc::FailureEffect::Random, fc::FailureEffect::Random, fc::FailureEffect::Hold,
      fc::FailureEffect::Zero, fc::FailureEffect::HardOver};
  EXPECT_EQ(r.config.effect, physical);
  EXPECT_EQ(r.config.stuck_frac_q16, 32768U);
  EXPECT_EQ(r.config.loe_k, 0.5F);
  EXPECT_EQ(r.config.table, fc::FailureTableKind::Rules);
  EXPECT_EQ(r.config.inject, fc::FailureInjectionPoint::Actuator);
}

TEST(FailureConfig, SetValuesConvert) {
  fc::ParamStore store(fc::kFailureParams);
  ASSERT_EQ(store.set("FW_AF_TRANS_FREQ", 4.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_LB_PROB", 0.1234567F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_MODE_THR", 2.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_VAL_THR", 0.5F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_SEED", 16777215.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_TRANS_FREQ", 3.0F), fc::ParamError::None);
  const fc::FailureConfigResult r = fc::load_failure_config(store);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.config.step_period_us, 333'333U);  // 1e6 / 3 rounded
  EXPECT_EQ(r.config.p_loop_ppm, 123'457U);      // 0.1234567 rounded to ppm
  EXPECT_EQ(r.config.effect[fc::index_of(fc::Actuator::Thr)], fc::FailureEffect::Value);
  EXPECT_EQ(r.config.value[fc::index_of(fc::Actuator::Thr)], 0.5F);
  EXPECT_EQ(r.config.seed, 16'777'215U);
  EXPECT_EQ(store.set("FW_AF_VAL_THR", -0.1F), fc::ParamError::OutOfRange) << "THR is 0..1";
}

TEST(FailureConfig, ProbabilitiesAboveOneAreAnErrorNamingTheParameter) {
  fc::ParamStore store(fc::kFailureParams);
  ASSERT_EQ(store.set("FW_AF_LB_PROB", 0.7F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_GS_PROB", 0.4F), fc::ParamError::None);
  const fc::FailureConfigResult r = fc::load_failure_config(store);
  EXPECT_EQ(r.error, fc::FailureConfigError::ProbabilitiesAbove1);
  EXPECT_EQ(r.param, "FW_AF_GS_PROB");
}

TEST(FailureConfig, SwitchChannelIsAParameterOffTheSticks) {
  fc::ParamStore store(fc::kFailureParams);
  // Channels 1-4 are roll, pitch, throttle and yaw (AETR): a switch there would fail the airframe
  // whenever a stick moved, so the range is 5..18 (the RC frame's 18 channels).
  EXPECT_EQ(store.set("FW_AF_RC_CHAN", 4.0F), fc::ParamError::OutOfRange);
  EXPECT_EQ(store.set("FW_AF_RC_CHAN", 19.0F), fc::ParamError::OutOfRange);
  EXPECT_EQ(store.set("FW_AF_RC_CHAN", 6.5F), fc::ParamError::NotInteger);
  ASSERT_EQ(store.set("FW_AF_RC_CHAN", 5.0F), fc::ParamError::None);
  EXPECT_EQ(fc::load_failure_config(store).config.rc_channel, 5U);
  ASSERT_EQ(store.set("FW_AF_RC_CHAN", 18.0F), fc::ParamError::None);
  EXPECT_EQ(fc::load_failure_config(store).config.rc_channel, 18U);
}

TEST(FailureConfig, MissingParameterIsNamed) {
  static constexpr std::array<fc::ParamDef, 1> kOnly{fc::kFailureParams[0]};  // FW_AF_EN alone
  const fc::ParamStore store(kOnly);
  const fc::FailureConfigResult r = fc::load_failure_config(store);
  EXPECT_EQ(r.error, fc::FailureConfigError::MissingParam);
  EXPECT_EQ(r.param, "FW_AF_LB_PROB");
}

}  // namespace

namespace {

TEST(SensorFailureConfig, ReadsTheJointRulesAndTheSensorEffects) {
  fc::ParamStore store(fc::kSensorFailureParams);
  fc::FailureConfig base{};
  base.p_loop_ppm = 250'000;
  base.p_ground_ppm = 500'000;
  base.max_order = 2;
  fc::SensorFailureConfigResult d = fc::load_sensor_failure_config(store, base);
  ASSERT_TRUE(d.ok());
  EXPECT_FALSE(d.config.joint) << "the actuator-only chain is the default";
  EXPECT_EQ(d.config.rules.max_order, 3U);
  EXPECT_EQ(d.config.rules.sensor_weight_ppm, 1'000'000U);
  EXPECT_EQ(d.config.injector.effect, fc::SensorInjectorConfig{}.effect) << "defaults agree";
  EXPECT_EQ(d.config.injector.magnitude, fc::SensorInjectorConfig{}.magnitude);

  ASSERT_EQ(store.set("FW_AF_SNS_EN", 1.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_SNS_W", 2.5F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_MODE_GPS", 1.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_MODE_GYRO", 0.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_AF_GPS_JUMP", 20.0F), fc::ParamError::None);
  const fc::SensorFailureConfigResult r = fc::load_sensor_failure_config(store, base);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.config.joint);
  EXPECT_EQ(r.config.rules.sensor_weight_ppm, 2'500'000U);
  EXPECT_EQ(r.config.rules.p_loop_ppm, 250'000U);
  EXPECT_EQ(r.config.rules.p_ground_ppm, 500'000U);
  EXPECT_EQ(r.config.rules.max_actuators, 2U);
  EXPECT_EQ(r.config.injector.effect[fc::index_of(fc::Sensor::Gps)], fc::SensorEffect::Jump);
  EXPECT_EQ(r.config.injector.effect[fc::index_of(fc::Sensor::Gyro)], fc::SensorEffect::Stuck);
  EXPECT_EQ(r.config.injector.effect[fc::index_of(fc::Sensor::Mag)], fc::SensorEffect::Offset);
  EXPECT_EQ(r.config.injector.magnitude[fc::index_of(fc::Sensor::Gps)], 20.0F);
  fc::SensorInjector inj;
  EXPECT_TRUE(inj.configure(r.config.injector, 1)) << "every loaded effect is the sensor's own";
}

TEST(SensorFailureConfig, AMissingParameterIsNamed) {
  fc::ParamStore store(fc::kFailureParams);
  const fc::SensorFailureConfigResult r = fc::load_sensor_failure_config(store, {});
  EXPECT_EQ(r.error, fc::FailureConfigError::MissingParam);
  EXPECT_EQ(r.param, "FW_AF_SNS_EN");
}

}  // namespace
