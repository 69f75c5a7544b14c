// SPDX-License-Identifier: MIT
#include "sim/cli/param_overrides.hpp"

#include <gtest/gtest.h>

#include "firmware/app/param_table.hpp"
#include "sim/cli/command_registry.hpp"

namespace cli = sim::cli;

namespace {
std::string error_of(const std::string& a) {
  try {
    cli::parse_param(fw::kParamTable, a, "--param");
  } catch (const cli::CommandError& e) {
    EXPECT_EQ(e.status, 2);
    return e.message;
  }
  return {};
}
std::string apply_error(const std::vector<std::string>& a) {
  fc::ParamStore s{fw::kParamTable};
  try {
    cli::apply_overrides(s, a);
  } catch (const cli::CommandError& e) {
    return e.message;
  }
  return {};
}
}  // namespace

TEST(ParamOverrides, ParsesAndChecks) {
  const cli::ParamSetting p = cli::parse_param(fw::kParamTable, "FW_RR_P=0.07", "--param");
  EXPECT_EQ(p.name, "FW_RR_P");
  EXPECT_EQ(p.value, 0.07F);
  EXPECT_EQ(cli::parse_param(fw::kParamTable, "FW_AF_SEED=16777215", "--param").value, 16777215.0F);
  // The bounds are floats (0.1F is a little above 0.1): the value as a float meets them.
  EXPECT_EQ(cli::parse_param(fw::kParamTable, "FW_R_TC=0.1", "--param").value, 0.1F);
  EXPECT_EQ(cli::parse_param(fw::kParamTable, "FW_R_TC=2.9", "--param").value, 2.9F);
  EXPECT_EQ(error_of("FW_R_TC=0.0999"),
            "--param 'FW_R_TC=0.0999': 0.0999 out of range [0.1, 2.9] s");
}

TEST(ParamOverrides, OutOfRangeIsNotCalledNotANumber) {
  // 1e50 is a number (beyond float, inside double): out of range, with the bounds and the unit.
  EXPECT_EQ(error_of("FW_R_TC=1e50"), "--param 'FW_R_TC=1e50': 1e+50 out of range [0.1, 2.9] s");
  // Beyond the double range too.
  EXPECT_EQ(error_of("FW_R_TC=1e400"), "--param 'FW_R_TC=1e400': 1e400 out of range [0.1, 2.9] s");
}

TEST(ParamOverrides, IntegerBoundsReadExactly) {
  // 2^24 + 1 rounds to 2^24 as a float: the check is made on the value as given.
  EXPECT_EQ(error_of("FW_AF_SEED=16777217"),
            "--param 'FW_AF_SEED=16777217': 16777217 out of range [0, 16777215]");
  EXPECT_EQ(error_of("FW_AF_SEED=16777216"),
            "--param 'FW_AF_SEED=16777216': 16777216 out of range [0, 16777215]");
  EXPECT_EQ(error_of("FW_AF_SEED=2.5"), "--param 'FW_AF_SEED=2.5': 2.5 is not an integer");
}

TEST(ParamOverrides, NamesTheProblem) {
  EXPECT_EQ(error_of("FW_NOPE=1"), "--param 'FW_NOPE=1': unknown parameter (see `fwsim params`)");
  EXPECT_EQ(error_of("FW_RR_P=abc"), "--param 'FW_RR_P=abc': 'abc' is not a number");
  EXPECT_EQ(error_of("FW_RR_P="), "--param 'FW_RR_P=': '' is not a number");
  EXPECT_EQ(error_of("FW_RR_P=nan"), "--param 'FW_RR_P=nan': not a finite number");
  EXPECT_EQ(error_of("=1"), "--param '=1': expected NAME=VALUE, e.g. FW_RR_P=0.05");
  EXPECT_EQ(error_of("FW_RR_P"), "--param 'FW_RR_P': expected NAME=VALUE, e.g. FW_RR_P=0.05");
}

TEST(ParamOverrides, ChecksAcrossParametersAsTheAppDoes) {
  // Each value is in range; together they exceed 1, which the flight application refuses.
  const std::string e = apply_error({"FW_AF_LB_PROB=0.7", "FW_AF_GS_PROB=0.5"});
  EXPECT_NE(e.find("FW_AF_LB_PROB + FW_AF_GS_PROB exceeds 1"), std::string::npos) << e;
  EXPECT_EQ(apply_error({"FW_AF_LB_PROB=0.5", "FW_AF_GS_PROB=0.5"}), "");
}

TEST(ParamOverrides, AllOrNothing) {
  fc::ParamStore s{fw::kParamTable};
  const float before = s.get("FW_RR_P");
  EXPECT_THROW(cli::apply_overrides(s, {"FW_RR_P=0.09", "FW_AF_LB_PROB=0.9", "FW_AF_GS_PROB=0.9"}),
               cli::CommandError);
  EXPECT_EQ(s.get("FW_RR_P"), before);
  cli::apply_overrides(s, {"FW_RR_P=0.09"});
  EXPECT_EQ(s.get("FW_RR_P"), 0.09F);
}
