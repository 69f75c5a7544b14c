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

TEST(ScriptedRcInput, FailureSwitchOnTheChannelGiven) {
  const std::array<hal::host::ScriptedRcInput::Window, 1> w{{{0, 10}}};
  hal::host::ScriptedRcInput rc5(w, 5);
  hal::RcFrame f;
  rc5.update(0);
  ASSERT_TRUE(rc5.latest(f));
  EXPECT_EQ(f.channel_count, 8U);
  EXPECT_EQ(f.pulse_us[4], 2000) << "1-based channel 5 is index 4";
  EXPECT_EQ(f.pulse_us[7], 1500) << "channel 8 is an ordinary centred channel then";
  // A switch above channel 8 widens the frame to reach it.
  hal::host::ScriptedRcInput rc12(w, 12);
  rc12.update(5);
  rc12.latest(f);
  EXPECT_EQ(f.channel_count, 12U);
  EXPECT_EQ(f.pulse_us[11], 2000);
  // Outside 1..18 no switch is sent at all.
  hal::host::ScriptedRcInput none(w, 0);
  none.update(0);
  none.latest(f);
  EXPECT_EQ(f.channel_count, 8U);
  for (std::size_t i = 3; i < 8; ++i) EXPECT_EQ(f.pulse_us[i], 1500) << i;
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
