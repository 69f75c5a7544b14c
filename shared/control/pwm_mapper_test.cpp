// SPDX-License-Identifier: MIT
#include "shared/control/pwm_mapper.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using fc::Actuator;

fc::ActuatorCommands commands() {
  fc::ActuatorCommands c;
  c[Actuator::AilL] = 0.3F;
  c[Actuator::AilR] = -1.0F;
  c[Actuator::Ele] = 0.5F;
  c[Actuator::Thr] = 0.7F;
  c[Actuator::Rud] = -0.25F;
  return c;
}

TEST(PwmMapper, DefaultMapping) {
  fc::PwmMapper p;
  // 1000..2000 us: pulse = 1500 + 500 s. THR: s = 2*0.7 - 1 = 0.4.
  const fc::PwmFrame f = p.map(commands(), true);
  EXPECT_EQ(f.pulse_us[0], 1650);  // AUX1 AIL_L
  EXPECT_EQ(f.pulse_us[1], 1000);  // AUX2 AIL_R
  EXPECT_EQ(f.pulse_us[2], 1750);  // AUX3 ELE
  EXPECT_EQ(f.pulse_us[3], 1700);  // AUX4 THR
  EXPECT_EQ(f.pulse_us[4], 1375);  // AUX5 RUD
  EXPECT_EQ(f.pulse_us[5], 1500);  // unassigned: disarmed value
}

TEST(PwmMapper, ThrottleSpansTheRange) {
  fc::PwmMapper p;
  fc::ActuatorCommands c;
  c[Actuator::Thr] = 0.0F;
  EXPECT_EQ(p.map(c, true).pulse_us[3], 1000);
  c[Actuator::Thr] = 1.0F;
  EXPECT_EQ(p.map(c, true).pulse_us[3], 2000);
}

TEST(PwmMapper, ReversalTrimRangeAndRounding) {
  fc::PwmConfig cfg;
  cfg.reverse_mask = 0b100;  // AUX3
  cfg.trim[0] = 0.1F;
  cfg.min_us = 1100;
  cfg.max_us = 1900;
  fc::PwmMapper p(cfg);
  const fc::PwmFrame f = p.map(commands(), true);
  // mid 1500, half 400. AUX1: 0.3 + 0.1 = 0.4 -> 1660. AUX3 reversed: -0.5 -> 1300.
  // AUX5: -0.25 -> 1400. AUX2 -1 -> 1100.
  EXPECT_EQ(f.pulse_us[0], 1660);
  EXPECT_EQ(f.pulse_us[2], 1300);
  EXPECT_EQ(f.pulse_us[4], 1400);
  EXPECT_EQ(f.pulse_us[1], 1100);
  fc::ActuatorCommands c;
  c[Actuator::AilL] = 0.0011F;  // 1500 + 400*(0.1011) = 1540.44 -> 1540
  EXPECT_EQ(p.map(c, true).pulse_us[0], 1540);
  c[Actuator::AilL] = 0.95F;  // 0.95 + 0.1 clamps at 1 -> 1900
  EXPECT_EQ(p.map(c, true).pulse_us[0], 1900);
}

TEST(PwmMapper, DisarmedAndBadCommands) {
  fc::PwmMapper p;
  const fc::PwmFrame d = p.map(commands(), false);
  for (std::size_t ch = 0; ch < fc::kAuxChannels; ++ch) {
    EXPECT_EQ(d.pulse_us[ch], ch == 3 ? 900 : 1500) << "AUX" << ch + 1;  // motor off on THR
  }
  fc::ActuatorCommands c = commands();
  c[Actuator::Rud] = std::nanf("");
  c[Actuator::Thr] = INFINITY;
  const fc::PwmFrame f = p.map(c, true);
  EXPECT_EQ(f.pulse_us[4], 1500);
  EXPECT_EQ(f.pulse_us[3], 900);
  EXPECT_EQ(p.nonfinite_commands(), 2U);
}

}  // namespace
