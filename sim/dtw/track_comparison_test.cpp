// SPDX-License-Identifier: MIT
#include "sim/dtw/track_comparison.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using sim::Point2;

std::vector<Point2> line(double offset) {
  std::vector<Point2> t;
  for (int k = 0; k <= 10; ++k) t.push_back({static_cast<double>(k), offset});
  return t;
}

TEST(TrackComparison, MissionPolylineStartsAndEndsAtHome) {
  std::vector<fc::MissionItem> items(4);
  items[0].command = fc::MissionCommand::Takeoff;
  items[0].north_m = 100.0F;
  items[1].north_m = 200.0F;
  items[1].east_m = 50.0F;
  items[2].command = fc::MissionCommand::ReturnToLaunch;
  items[3].north_m = 999.0F;  // after RTL: never reached
  const auto p = sim::mission_polyline(items);
  ASSERT_EQ(p.size(), 4U);
  EXPECT_EQ(p[0].x, 0.0);
  EXPECT_EQ(p[1].x, 100.0);
  EXPECT_EQ(p[2].x, 200.0);
  EXPECT_EQ(p[2].y, 50.0);
  EXPECT_EQ(p[3].x, 0.0);
  EXPECT_EQ(p[3].y, 0.0);
}

// A DO_JUMP has no position: it keeps the item-indexed legs (item i's leg is plan[i] -> plan[i+1],
// as the track metrics read them), and its loop is drawn once.
TEST(TrackComparison, MissionPolylineKeepsItemLegsAtAJump) {
  std::vector<fc::MissionItem> items(4);
  items[0].north_m = 100.0F;
  items[1].north_m = 100.0F;
  items[1].east_m = 100.0F;
  items[2].command = fc::MissionCommand::DoJump;
  items[2].jump_target = 0;
  items[2].jump_repeat = 1;
  items[3].north_m = 0.0F;
  items[3].east_m = 100.0F;
  const auto p = sim::mission_polyline(items);
  ASSERT_EQ(p.size(), 5U);
  EXPECT_EQ(p[3].x, 100.0);  // the jump: where item 1 is
  EXPECT_EQ(p[3].y, 100.0);
  EXPECT_EQ(p[4].x, 0.0);
  EXPECT_EQ(p[4].y, 100.0);
}

TEST(TrackComparison, PlanIsResampledToTheTrack) {
  const std::vector<Point2> plan{{0, 0}, {10, 0}};
  const auto on = sim::compare_track_to_plan(line(0.0), plan);
  EXPECT_NEAR(on.distance_m, 0.0, 1e-12);
  EXPECT_EQ(on.path_length, 11U);
  // 1 m to the side: every cell costs at least 1 m and the diagonal costs exactly 1 m per sample.
  const auto off = sim::compare_track_to_plan(line(1.0), plan);
  EXPECT_NEAR(off.distance_m, 11.0, 1e-12);
  EXPECT_NEAR(off.mean_deviation_m(), 1.0, 1e-12);
}

TEST(TrackComparison, SelfSimilarityPairsEveryFlightOnce) {
  const std::vector<std::vector<Point2>> tracks{line(0.0), line(1.0), line(3.0)};
  const auto pairs = sim::self_similarity(tracks);
  ASSERT_EQ(pairs.size(), 3U);
  EXPECT_EQ(pairs[0].first, 0U);
  EXPECT_EQ(pairs[0].second, 1U);
  EXPECT_NEAR(pairs[0].result.distance_m, 11.0, 1e-12);
  EXPECT_EQ(pairs[1].second, 2U);
  EXPECT_NEAR(pairs[1].result.distance_m, 33.0, 1e-12);
  EXPECT_EQ(pairs[2].first, 1U);
  EXPECT_NEAR(pairs[2].result.distance_m, 22.0, 1e-12);
}

}  // namespace
