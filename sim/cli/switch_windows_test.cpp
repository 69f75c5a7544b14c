// SPDX-License-Identifier: MIT
#include "sim/cli/switch_windows.hpp"

#include <gtest/gtest.h>

#include "sim/cli/command_registry.hpp"

namespace {

std::string error_of(const std::string& spec) {
  try {
    sim::cli::parse_switch_windows({spec});
  } catch (const sim::cli::CommandError& e) {
    EXPECT_EQ(e.status, 2);
    return e.message;
  }
  return "";
}

TEST(SwitchWindows, SecondsBecomeHalfOpenMicrosecondWindows) {
  const auto w = sim::cli::parse_switch_windows({"60:120", "0.57:1e3"});
  ASSERT_EQ(w.size(), 2U);
  EXPECT_EQ(w[0].on_us, 60'000'000U);
  EXPECT_EQ(w[0].off_us, 120'000'000U);
  EXPECT_EQ(w[1].on_us, 570'000U) << "rounded, not truncated (0.57 * 1e6 is 569999.99...)";
  EXPECT_EQ(w[1].off_us, 1'000'000'000U);
  EXPECT_TRUE(sim::cli::parse_switch_windows({}).empty());
}

TEST(SwitchWindows, BadWindowsNameTheOptionAndTheWindow) {
  EXPECT_EQ(error_of("60"), "--failure-switch '60': expected ON_S:OFF_S, e.g. 60:120");
  EXPECT_EQ(error_of("60:12x"), "--failure-switch '60:12x': expected ON_S:OFF_S, e.g. 60:120");
  EXPECT_EQ(error_of(" 6:12"), "--failure-switch ' 6:12': expected ON_S:OFF_S, e.g. 60:120");
  EXPECT_EQ(error_of("a:b"), "--failure-switch 'a:b': expected ON_S:OFF_S, e.g. 60:120");
  EXPECT_EQ(error_of("120:60"), "--failure-switch '120:60': need 0 <= ON_S < OFF_S <= 1e9 s");
  EXPECT_EQ(error_of("-1:60"), "--failure-switch '-1:60': need 0 <= ON_S < OFF_S <= 1e9 s");
  EXPECT_EQ(error_of("0:inf"), "--failure-switch '0:inf': need 0 <= ON_S < OFF_S <= 1e9 s");
  EXPECT_EQ(error_of("nan:1"), "--failure-switch 'nan:1': need 0 <= ON_S < OFF_S <= 1e9 s");
  EXPECT_EQ(error_of("0:1e300"), "--failure-switch '0:1e300': need 0 <= ON_S < OFF_S <= 1e9 s");
}

}  // namespace
