// SPDX-License-Identifier: MIT
#include "shared/control/mixer_params.hpp"

#include <gtest/gtest.h>

#include "shared/control/mixer.hpp"
#include "shared/control/pwm_mapper.hpp"

namespace {

using fc::Actuator;

TEST(MixerParams, DefaultsGiveTheDefaultConfigs) {
  const fc::ParamStore store(fc::kMixerParams);
  const fc::MixerParamsResult r = fc::mixer_config(store);
  ASSERT_EQ(r.error, fc::MixerConfigError::None);
  const fc::MixerConfig dm;
  const fc::PwmConfig dp;
  for (std::size_t k = 0; k < fc::kActuatorCount; ++k) {
    EXPECT_EQ(r.mixer.outputs[k].input, dm.outputs[k].input);
    EXPECT_FLOAT_EQ(r.mixer.outputs[k].pos_scale, 1.0F);
    EXPECT_FLOAT_EQ(r.mixer.outputs[k].min, dm.outputs[k].min);
  }
  EXPECT_EQ(r.pwm.actuator_on_aux, dp.actuator_on_aux);
  EXPECT_EQ(r.pwm.disarmed_us, dp.disarmed_us);
  EXPECT_EQ(r.pwm.min_us, 1000);
  EXPECT_EQ(r.pwm.max_us, 2000);
}

TEST(MixerParams, ReversalTrimAndLimitsReachTheMixer) {
  fc::ParamStore store(fc::kMixerParams);
  const std::array<fc::ParamAssignment, 5> a{{{"MIX_ELE_REV", 1.0F},
                                              {"MIX_ELE_TRIM", 0.1F},
                                              {"MIX_RUD_MAX", 0.5F},
                                              {"MIX_THR_REV", 1.0F},
                                              {"PWM_AUX_REV", 4.0F}}};
  ASSERT_EQ(store.set_all(a).error, fc::ParamError::None);
  const fc::MixerParamsResult r = fc::mixer_config(store);
  ASSERT_EQ(r.error, fc::MixerConfigError::None);
  fc::Mixer m(r.mixer);
  const fc::ActuatorCommands c = m.mix({0.0F, 0.2F, 0.9F, 0.7F});
  EXPECT_FLOAT_EQ(c[Actuator::Ele], -0.1F);  // -0.2 + 0.1
  EXPECT_FLOAT_EQ(c[Actuator::Rud], 0.5F);
  EXPECT_NEAR(c[Actuator::Thr], 0.3F, 1e-6F);  // 1 - 0.7
  EXPECT_EQ(r.pwm.reverse_mask, 0b100);
}

TEST(MixerParams, AuxAssignmentMovesDisarmedMotorValue) {
  fc::ParamStore store(fc::kMixerParams);
  const std::array<fc::ParamAssignment, 3> swap{
      {{"MIX_THR_AUX", 1.0F}, {"MIX_AILL_AUX", 4.0F}, {"PWM_AUX_DIS5", 1520.0F}}};
  ASSERT_EQ(store.set_all(swap).error, fc::ParamError::None);
  const fc::MixerParamsResult r = fc::mixer_config(store);
  ASSERT_EQ(r.error, fc::MixerConfigError::None);
  EXPECT_EQ(r.pwm.actuator_on_aux[0], fc::index_of(Actuator::Thr));
  EXPECT_EQ(r.pwm.actuator_on_aux[3], fc::index_of(Actuator::AilL));
  EXPECT_EQ(r.pwm.disarmed_us[0], 900);   // throttle: PWM_MOTOR_OFF
  EXPECT_EQ(r.pwm.disarmed_us[3], 1500);  // surface: PWM_AUX_DISARMED
  EXPECT_EQ(r.pwm.disarmed_us[4], 1520);  // explicit PWM_AUX_DIS5
  fc::PwmMapper p(r.pwm);
  fc::ActuatorCommands c;
  c[Actuator::Thr] = 0.25F;  // s = -0.5 -> 1250 on AUX1
  EXPECT_EQ(p.map(c, true).pulse_us[0], 1250);
}

TEST(MixerParams, SharedAuxChannelRejected) {
  fc::ParamStore store(fc::kMixerParams);
  ASSERT_EQ(store.set("MIX_RUD_AUX", 1.0F), fc::ParamError::None);  // AIL_L is on AUX1 already
  const fc::MixerParamsResult r = fc::mixer_config(store);
  EXPECT_EQ(r.error, fc::MixerConfigError::AuxShared);
  EXPECT_EQ(r.offending_name, "MIX_RUD_AUX");
  EXPECT_EQ(r.pwm.actuator_on_aux, fc::PwmConfig{}.actuator_on_aux);  // defaults on error
}

TEST(MixerParams, LimitOrderRejected) {
  fc::ParamStore store(fc::kMixerParams);
  const std::array<fc::ParamAssignment, 2> a{{{"MIX_ELE_MIN", 0.5F}, {"MIX_ELE_MAX", 0.2F}}};
  ASSERT_EQ(store.set_all(a).error, fc::ParamError::None);
  const fc::MixerParamsResult r = fc::mixer_config(store);
  EXPECT_EQ(r.error, fc::MixerConfigError::LimitOrder);
  EXPECT_EQ(r.offending_name, "MIX_ELE_MIN");
}

TEST(MixerParams, BoundsAndMissing) {
  fc::ParamStore store(fc::kMixerParams);
  EXPECT_EQ(store.set("PWM_AUX_MIN", 700.0F), fc::ParamError::OutOfRange);
  EXPECT_EQ(store.set("MIX_THR_AUX", 9.0F), fc::ParamError::OutOfRange);
  EXPECT_EQ(store.set("MIX_THR_AUX", 2.5F), fc::ParamError::NotInteger);
  const fc::ParamStore partial(std::span(fc::kMixerParams).first(10));
  EXPECT_EQ(fc::mixer_config(partial).error, fc::MixerConfigError::MissingParam);
  EXPECT_EQ(fc::mixer_config(partial).offending_name, "MIX_ELE_REV");
}

}  // namespace
