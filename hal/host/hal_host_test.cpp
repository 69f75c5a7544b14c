// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "hal/host/actuator_sink.hpp"
#include "hal/host/scripted_rc_input.hpp"
#include "hal/host/sim_clock.hpp"
#include "hal/host/stdout_console.hpp"

namespace {

TEST(SimClock, AdvancesOnlyWhenTold) {
  hal::host::SimClock c;
  EXPECT_EQ(c.now_us(), 0U);
  c.advance_us(1000);
  c.advance_us(3000);
  EXPECT_EQ(c.now_us(), 4000U);
}

TEST(ActuatorSink, PulsesMapToTheProjectRanges) {
  hal::host::ActuatorSink s;
  s.set_pulse_us(0, 2000);  // AIL_L full positive
  s.set_pulse_us(1, 1000);  // AIL_R full negative
  s.set_pulse_us(2, 1750);  // ELE +0.5
  s.set_pulse_us(3, 1250);  // THR 0.25
  s.set_pulse_us(4, 900);   // clamped to 1000: RUD -1
  EXPECT_EQ(s.latched()[fc::Actuator::AilL], 0.0F) << "nothing changes before commit";
  s.commit();
  EXPECT_FLOAT_EQ(s.latched()[fc::Actuator::AilL], 1.0F);
  EXPECT_FLOAT_EQ(s.latched()[fc::Actuator::AilR], -1.0F);
  EXPECT_FLOAT_EQ(s.latched()[fc::Actuator::Ele], 0.5F);
  EXPECT_FLOAT_EQ(s.latched()[fc::Actuator::Thr], 0.25F);
  EXPECT_FLOAT_EQ(s.latched()[fc::Actuator::Rud], -1.0F);
  s.set_pulse_us(8, 1500);
  EXPECT_EQ(s.rejected(), 1U);
}

TEST(ScriptedRcInput, FailureSwitchOnChannel8InsideWindows) {
  const std::array<hal::host::ScriptedRcInput::Window, 1> w{{{10'000'000, 20'000'000}}};
  hal::host::ScriptedRcInput rc(w);
  hal::RcFrame f;
  EXPECT_FALSE(rc.latest(f)) << "no frame before the first update";
  rc.update(9'999'999);
  ASSERT_TRUE(rc.latest(f));
  EXPECT_EQ(f.pulse_us[7], 1000);
  rc.update(10'000'000);
  rc.latest(f);
  EXPECT_EQ(f.pulse_us[7], 2000);
  EXPECT_GT(f.pulse_us[7], 1500) << "above 1500 us means on";
  rc.update(20'000'000);
  rc.latest(f);
  EXPECT_EQ(f.pulse_us[7], 1000) << "the window is half-open";
}

TEST(StdoutConsole, WritesTheText) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  hal::host::StdoutConsole c(f);
  c.write("hello");
  std::rewind(f);
  char buf[8] = {};
  EXPECT_EQ(std::fread(buf, 1, sizeof buf, f), 5U);
  EXPECT_STREQ(buf, "hello");
  std::fclose(f);
}

}  // namespace
