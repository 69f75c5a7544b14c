// SPDX-License-Identifier: MIT
#include "shared/params/param_store.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr std::array<fc::ParamDef, 3> kTable{{
    {"FW_RR_P", fc::ParamType::Float, 0.05F, 0.005F, 1.0F, "", "roll rate P"},
    {"FW_L1_PERIOD", fc::ParamType::Float, 20.0F, 1.0F, 50.0F, "s", "L1 period"},
    {"FW_W_EN", fc::ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "wheel controller"},
}};
static_assert(fc::param_table_valid(kTable));

TEST(ParamStore, DefaultsAndLookup) {
  fc::ParamStore s(kTable);
  EXPECT_FLOAT_EQ(s.get("FW_RR_P"), 0.05F);
  EXPECT_FLOAT_EQ(s.get("FW_L1_PERIOD"), 20.0F);
  EXPECT_TRUE(std::isnan(s.get("NOPE")));
}

TEST(ParamStore, RejectsAndChangesNothing) {
  fc::ParamStore s(kTable);
  const auto gen = s.generation();
  EXPECT_EQ(s.set("FW_RR_Q", 0.1F), fc::ParamError::UnknownName);
  EXPECT_EQ(s.set("FW_RR_P", 2.0F), fc::ParamError::OutOfRange);
  EXPECT_EQ(s.set("FW_RR_P", NAN), fc::ParamError::NotFinite);
  EXPECT_EQ(s.set("FW_W_EN", 0.5F), fc::ParamError::NotInteger);
  EXPECT_FLOAT_EQ(s.get("FW_RR_P"), 0.05F);
  EXPECT_EQ(s.generation(), gen);
  EXPECT_EQ(s.set("FW_RR_P", 0.2F), fc::ParamError::None);
  EXPECT_FLOAT_EQ(s.get("FW_RR_P"), 0.2F);
  EXPECT_GT(s.generation(), gen);
}

TEST(ParamStore, BatchIsAllOrNothing) {
  fc::ParamStore s(kTable);
  const std::array<fc::ParamAssignment, 2> bad{{{"FW_RR_P", 0.3F}, {"FW_L1_PERIOD", 99.0F}}};
  const auto r = s.set_all(bad);
  EXPECT_EQ(r.error, fc::ParamError::OutOfRange);
  EXPECT_EQ(r.index, 1U);
  EXPECT_FLOAT_EQ(s.get("FW_RR_P"), 0.05F);
  const std::array<fc::ParamAssignment, 2> good{{{"FW_RR_P", 0.3F}, {"FW_L1_PERIOD", 16.0F}}};
  EXPECT_EQ(s.set_all(good).error, fc::ParamError::None);
  EXPECT_FLOAT_EQ(s.get("FW_L1_PERIOD"), 16.0F);
}

TEST(ParamTable, CompileTimeChecksCatchBadTables) {
  constexpr std::array<fc::ParamDef, 2> dup{
      {{"A", fc::ParamType::Float, 0, 0, 1, "", ""}, {"A", fc::ParamType::Float, 0, 0, 1, "", ""}}};
  static_assert(!fc::param_table_valid(dup));
  constexpr std::array<fc::ParamDef, 1> out{{{"B", fc::ParamType::Float, 2, 0, 1, "", ""}}};
  static_assert(!fc::param_table_valid(out));
  constexpr auto joined = fc::join_param_tables(kTable, out);
  static_assert(joined.size() == 4 && joined[3].name == "B");
  SUCCEED();
}

}  // namespace
