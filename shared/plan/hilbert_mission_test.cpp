// SPDX-License-Identifier: MIT
#include "shared/plan/hilbert_mission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shared/params/param_store.hpp"

namespace {

using fc::MissionCommand;

std::vector<fc::MissionItem> mission(const fc::HilbertPlanConfig& cfg) {
  std::vector<fc::MissionItem> items(fc::kHilbertMissionSize);
  const auto r = fc::build_hilbert_mission(cfg, items);
  EXPECT_EQ(r.error, fc::HilbertPlanError::None);
  items.resize(r.count);
  return items;
}

TEST(HilbertMission, AssemblyTakeoffCurvesReturn) {
  const fc::HilbertPlanConfig cfg;
  const auto m = mission(cfg);
  ASSERT_EQ(m.size(), 342U);  // 1 + 4 + 16 + 64 + 256 + 1
  EXPECT_EQ(m.front().command, MissionCommand::Takeoff);
  EXPECT_EQ(m.front().north_m, 100.0F);  // half the 200 m lead-in
  EXPECT_EQ(m.front().east_m, 0.0F);
  EXPECT_EQ(m.back().command, MissionCommand::ReturnToLaunch);
  for (std::size_t i = 1; i + 1 < m.size(); ++i) {
    EXPECT_EQ(m[i].command, MissionCommand::Waypoint) << i;
    EXPECT_EQ(m[i].alt_m, 50.0F) << i;
  }
  EXPECT_EQ(m.front().alt_m, 50.0F);
}

TEST(HilbertMission, QuadrantPlacementAndSpacing) {
  const fc::HilbertPlanConfig cfg;  // F = 2560 m: field east [-1280, 1280], north [200, 2760]
  const auto m = mission(cfg);
  const float centre_north = 200.0F + 1280.0F;
  struct Quadrant {
    std::size_t first, count;
    bool east, north;
    float spacing;  // F / 2^(n+1)
  };
  const Quadrant quads[] = {{1, 4, false, false, 640.0F},
                            {5, 16, false, true, 320.0F},
                            {21, 64, true, true, 160.0F},
                            {85, 256, true, false, 80.0F}};
  for (const auto& q : quads) {
    for (std::size_t i = q.first; i < q.first + q.count; ++i) {
      EXPECT_EQ(m[i].east_m > 0.0F, q.east) << i;
      EXPECT_EQ(m[i].north_m > centre_north, q.north) << i;
      EXPECT_LT(std::fabs(m[i].east_m), 1280.0F) << i;
      EXPECT_LT(std::fabs(m[i].north_m - centre_north), 1280.0F) << i;
      if (i > q.first) {
        const float d = std::hypot(m[i].east_m - m[i - 1].east_m, m[i].north_m - m[i - 1].north_m);
        EXPECT_FLOAT_EQ(d, q.spacing) << i;
      }
    }
  }
  // Order-1 start: (-0.5, -0.5) mirrored into the south-west quadrant is (-0.75, -0.75) of the
  // field.
  EXPECT_FLOAT_EQ(m[1].east_m, -960.0F);
  EXPECT_FLOAT_EQ(m[1].north_m, centre_north - 960.0F);
  // Order-4 end: (15/16, -15/16) anti-mirrored into the south-east quadrant is (31/32, -31/32).
  EXPECT_FLOAT_EQ(m[340].east_m, 1240.0F);
  EXPECT_FLOAT_EQ(m[340].north_m, centre_north - 1240.0F);
  // Hand-overs between quadrants are short: at most one order-1 cell diagonal (640 sqrt 2 m).
  for (std::size_t i : {std::size_t{5}, std::size_t{21}, std::size_t{85}}) {
    const float d = std::hypot(m[i].east_m - m[i - 1].east_m, m[i].north_m - m[i - 1].north_m);
    EXPECT_LT(d, 640.0F * 1.4143F) << i;
  }
}

TEST(HilbertMission, ScalesWithFieldSize) {
  fc::HilbertPlanConfig cfg;
  cfg.field_size_m = 3200.0F;
  cfg.lead_in_m = 0.0F;
  cfg.altitude_m = 80.0F;
  const auto m = mission(cfg);
  EXPECT_FLOAT_EQ(std::hypot(m[86].east_m - m[85].east_m, m[86].north_m - m[85].north_m), 100.0F);
  EXPECT_EQ(m[100].alt_m, 80.0F);
}

TEST(HilbertMission, RejectsBadConfigAndShortBuffer) {
  std::vector<fc::MissionItem> items(fc::kHilbertMissionSize);
  fc::HilbertPlanConfig cfg;
  cfg.field_size_m = std::nanf("");
  EXPECT_EQ(fc::build_hilbert_mission(cfg, items).error, fc::HilbertPlanError::FieldSize);
  cfg = {};
  cfg.altitude_m = -1.0F;
  EXPECT_EQ(fc::build_hilbert_mission(cfg, items).error, fc::HilbertPlanError::Altitude);
  cfg = {};
  cfg.cruise_speed_m_s = 100.0F;
  EXPECT_EQ(fc::build_hilbert_mission(cfg, items).error, fc::HilbertPlanError::CruiseSpeed);
  cfg = {};
  cfg.lead_in_m = -5.0F;
  EXPECT_EQ(fc::build_hilbert_mission(cfg, items).error, fc::HilbertPlanError::LeadIn);
  cfg = {};
  const auto r = fc::build_hilbert_mission(cfg, std::span(items).first(341));
  EXPECT_EQ(r.error, fc::HilbertPlanError::BufferTooSmall);
  EXPECT_EQ(r.count, 0U);
}

TEST(HilbertMission, DefaultsAreFlyableWithPx4Defaults) {
  const auto f = fc::check_flyable(fc::HilbertPlanConfig{});
  // R = 15^2 / (9.80665 tan 50 deg) = 225 / 11.687 = 19.25 m; L1 = 0.75 * 20 / pi * 15 = 71.62 m.
  EXPECT_NEAR(f.min_turn_radius_m, 19.25F, 0.01F);
  EXPECT_NEAR(f.acceptance_radius_m, 71.62F, 0.01F);
  EXPECT_NEAR(f.min_spacing_m, 71.62F, 0.01F);
  EXPECT_FLOAT_EQ(f.order4_spacing_m, 80.0F);
  EXPECT_TRUE(f.ok);

  fc::HilbertPlanConfig small;
  small.field_size_m = 2000.0F;  // 62.5 m legs: shorter than the acceptance radius
  EXPECT_FALSE(fc::check_flyable(small).ok);

  fc::HilbertPlanConfig fast;
  fast.cruise_speed_m_s = 30.0F;  // R = 77 m, U-turn needs 154 m
  const auto ff = fc::check_flyable(fast);
  EXPECT_NEAR(ff.min_spacing_m, 2.0F * 900.0F / (9.80665F * std::tan(0.872665F)), 0.05F);
  EXPECT_FALSE(ff.ok);
}

TEST(HilbertMission, ConfigFromParameters) {
  fc::ParamStore store(fc::kHilbertPlanParams);
  EXPECT_EQ(store.set("PLN_FIELD_SIZE", 3000.0F), fc::ParamError::None);
  const auto cfg = fc::hilbert_plan_config(store);
  EXPECT_EQ(cfg.field_size_m, 3000.0F);
  EXPECT_EQ(cfg.altitude_m, 50.0F);
  EXPECT_EQ(cfg.cruise_speed_m_s, 15.0F);
  EXPECT_EQ(cfg.lead_in_m, 200.0F);
}

}  // namespace
