// SPDX-License-Identifier: MIT
#include "sim/failure/failure_table_file.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sim/failure/failure_input_error.hpp"

namespace {

std::string error_of(const std::string& json, bool allow = false) {
  try {
    (void)sim::parse_failure_table(json, "t.json", allow);
  } catch (const sim::FailureInputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(FailureTableFile, ExampleFileLoadsWithExactRows) {
  const sim::LoadedFailureTable t =
      sim::load_failure_table_file(std::string(FC_FAILURE_TESTDATA) + "/example_table.json");
  ASSERT_EQ(t.table.size(), 4U);
  EXPECT_EQ(t.table.mask(3), 1U | 16U);
  EXPECT_TRUE(t.warnings.empty());
  for (std::size_t i = 0; i < 4; ++i) {
    std::uint64_t sum = 0;
    for (std::size_t j = 0; j < 4; ++j) sum += t.table.weight(i, j);
    EXPECT_EQ(sum, fc::kProbabilityOne);
  }
  // 0.5 is exact in 2^-32 units; 0.3 = 1288490188.8 and 0.2 = 858993459.2: floors sum to
  // 2^32 - 1, and the one spare unit goes to the larger fractional part (0.3's .8).
  EXPECT_EQ(t.table.weight(1, 0), fc::kProbabilityOne / 2);
  EXPECT_EQ(t.table.weight(1, 1), 1288490189U);
  EXPECT_EQ(t.table.weight(1, 3), 858993459U);
}

TEST(FailureTableFile, ThirdsThatDoNotAddUpInDecimalStillSumExactly) {
  const auto t = sim::parse_failure_table(
      R"({"states": [[], ["ELE"]], "matrix": [[0.3333333, 0.6666667], [1, 0]]})", "t.json");
  EXPECT_EQ(t.table.weight(0, 0) + t.table.weight(0, 1), fc::kProbabilityOne);
}

TEST(FailureTableFile, UnknownActuatorIsNamed) {
  const std::string e = error_of(R"({"states": [[], ["AIL_X"]], "matrix": [[1, 0], [1, 0]]})");
  EXPECT_TRUE(contains(e, "t.json")) << e;
  EXPECT_TRUE(contains(e, "state 1")) << e;
  EXPECT_TRUE(contains(e, "unknown actuator \"AIL_X\"")) << e;
}

TEST(FailureTableFile, ForbiddenCombinationsAreNamed) {
  const std::string ail =
      error_of(R"({"states": [[], ["AIL_L", "AIL_R"]], "matrix": [[1, 0], [1, 0]]})");
  EXPECT_TRUE(contains(ail, "state 1 (AIL_L+AIL_R): forbidden combination")) << ail;
  const std::string et = error_of(
      R"({"states": [[], ["RUD"], ["ELE", "THR", "RUD"]], "matrix": [[0.5,0.5,0],[0.5,0,0.5],[1,0,0]]})");
  EXPECT_TRUE(contains(et, "state 2 (ELE+THR+RUD): forbidden combination")) << et;
}

TEST(FailureTableFile, RowNotSummingToOneIsNamed) {
  const std::string e =
      error_of(R"({"states": [[], ["THR"]], "matrix": [[0.5, 0.5], [0.5, 0.45]]})");
  EXPECT_TRUE(contains(e, "matrix row 1 (THR) sums to 0.95, not 1")) << e;
}

TEST(FailureTableFile, UnreachableStateIsReportedAndCanBeAllowed) {
  const std::string json =
      R"({"states": [[], ["RUD"], ["AIL_L"]], "matrix": [[0.5, 0.5, 0], [1, 0, 0], [0.5, 0, 0.5]]})";
  const std::string e = error_of(json);
  EXPECT_TRUE(contains(e, "unreachable from ground: state 2 (AIL_L)")) << e;
  const auto allowed = sim::parse_failure_table(json, "t.json", true);
  ASSERT_EQ(allowed.warnings.size(), 1U);
  EXPECT_TRUE(contains(allowed.warnings[0], "state 2 (AIL_L)"));
  EXPECT_EQ(allowed.table.size(), 3U);
  const auto in_file = sim::parse_failure_table(
      R"({"states": [[], ["RUD"], ["AIL_L"]], "matrix": [[0.5, 0.5, 0], [1, 0, 0], [0.5, 0, 0.5]],
          "allow_unreachable": true})",
      "t.json");
  EXPECT_EQ(in_file.warnings.size(), 1U);
}

TEST(FailureTableFile, OtherMistakesGetClearErrors) {
  EXPECT_TRUE(contains(error_of("{"), "not valid JSON"));
  EXPECT_TRUE(contains(error_of(R"({"states": [[]]})"), "missing list \"matrix\""));
  EXPECT_TRUE(
      contains(error_of(R"({"states": [["ELE"]], "matrix": [[1]]})"), "state 0 must be ground"));
  EXPECT_TRUE(contains(
      error_of(R"({"states": [[], ["ELE"], ["ELE"]], "matrix": [[1,0,0],[1,0,0],[1,0,0]]})"),
      "state 2 (ELE) repeats state 1"));
  EXPECT_TRUE(contains(error_of(R"({"states": [[], ["ELE"]], "matrix": [[1, 0]]})"),
                       "has 1 rows, expected 2"));
  EXPECT_TRUE(contains(error_of(R"({"states": [[], ["ELE"]], "matrix": [[1.5, -0.5], [1, 0]]})"),
                       "outside [0, 1]"));
  EXPECT_TRUE(contains(error_of(R"({"states": [[], ["ELE", "ELE"]], "matrix": [[1, 0], [1, 0]]})"),
                       "listed twice"));
  EXPECT_TRUE(contains(error_of(R"({"states": [[]], "matrix": [[1]], "matrx": 1})"),
                       "unknown key \"matrx\""));
  EXPECT_THROW((void)sim::load_failure_table_file("/nonexistent/t.json"), sim::FailureInputError);
}

}  // namespace

TEST(FailureTableFile, HashIsOfTheTableFlownNotOfTheText) {
  const auto a = sim::parse_failure_table(R"({"states": [[], ["RUD"]],
    "matrix": [[0.5, 0.5], [0.25, 0.75]]})",
                                          "a.json");
  const auto b = sim::parse_failure_table(
      R"({"comment": "same", "states":[[],["RUD"]],"matrix":[[5e-1,0.5],[0.250,0.75]]})", "b.json");
  const auto c = sim::parse_failure_table(R"({"states": [[], ["RUD"]],
    "matrix": [[0.5, 0.5], [0.26, 0.74]]})",
                                          "c.json");
  const auto d = sim::parse_failure_table(R"({"states": [[], ["ELE"]],
    "matrix": [[0.5, 0.5], [0.25, 0.75]]})",
                                          "d.json");
  EXPECT_EQ(sim::failure_table_fnv1a64(a.table), sim::failure_table_fnv1a64(b.table));
  EXPECT_NE(sim::failure_table_fnv1a64(a.table), sim::failure_table_fnv1a64(c.table));
  EXPECT_NE(sim::failure_table_fnv1a64(a.table), sim::failure_table_fnv1a64(d.table));
}
