// SPDX-License-Identifier: MIT
#include "shared/control/mixer.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using fc::Actuator;

TEST(Mixer, DefaultIsTheIdentityOfTheSignConvention) {
  fc::Mixer m;
  const fc::ActuatorCommands c = m.mix({0.3F, -0.2F, 0.1F, 0.7F});
  EXPECT_FLOAT_EQ(c[Actuator::AilL], 0.3F);  // both ailerons +roll: both roll right
  EXPECT_FLOAT_EQ(c[Actuator::AilR], 0.3F);
  EXPECT_FLOAT_EQ(c[Actuator::Ele], -0.2F);
  EXPECT_FLOAT_EQ(c[Actuator::Thr], 0.7F);
  EXPECT_FLOAT_EQ(c[Actuator::Rud], 0.1F);
}

TEST(Mixer, ClampsToOutputLimits) {
  fc::Mixer m;
  const fc::ActuatorCommands c = m.mix({1.5F, -3.0F, 0.0F, 1.2F});
  EXPECT_FLOAT_EQ(c[Actuator::AilL], 1.0F);
  EXPECT_FLOAT_EQ(c[Actuator::Ele], -1.0F);
  EXPECT_FLOAT_EQ(c[Actuator::Thr], 1.0F);
  EXPECT_FLOAT_EQ(m.mix({0, 0, 0, -0.5F})[Actuator::Thr], 0.0F);
}

TEST(Mixer, SimpleMixerScalesOffsetAndLimits) {
  fc::MixerConfig cfg;
  cfg.outputs[fc::index_of(Actuator::Ele)] = {
      fc::MixerInput::Pitch, -1.0F, -1.0F, 0.1F, -1.0F, 1.0F};
  cfg.outputs[fc::index_of(Actuator::AilL)] = {fc::MixerInput::Roll, 0.5F, 1.0F, 0.0F, -0.3F, 1.0F};
  fc::Mixer m(cfg);
  // ELE reversed with trim: -0.2 * -1 + 0.1 = 0.3
  EXPECT_FLOAT_EQ(m.mix({0.0F, -0.2F, 0.0F, 0.0F})[Actuator::Ele], 0.3F);
  // AIL_L differential: -0.4 * 0.5 = -0.2; +0.4 * 1 = 0.4; -0.8 * 0.5 = -0.4 -> limit -0.3
  EXPECT_FLOAT_EQ(m.mix({-0.4F, 0, 0, 0})[Actuator::AilL], -0.2F);
  EXPECT_FLOAT_EQ(m.mix({0.4F, 0, 0, 0})[Actuator::AilL], 0.4F);
  EXPECT_FLOAT_EQ(m.mix({-0.8F, 0, 0, 0})[Actuator::AilL], -0.3F);
}

TEST(Mixer, NonFiniteInputHoldsTrimAndCounts) {
  fc::MixerConfig cfg;
  cfg.outputs[fc::index_of(Actuator::AilR)].offset = 0.05F;
  fc::Mixer m(cfg);
  const fc::ActuatorCommands c = m.mix({std::nanf(""), 0.2F, 0.0F, 0.5F});
  EXPECT_FLOAT_EQ(c[Actuator::AilL], 0.0F);
  EXPECT_FLOAT_EQ(c[Actuator::AilR], 0.05F);
  EXPECT_FLOAT_EQ(c[Actuator::Ele], 0.2F);
  EXPECT_EQ(m.nonfinite_inputs(), 1U);
}

}  // namespace
