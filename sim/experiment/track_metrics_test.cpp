// SPDX-License-Identifier: MIT
#include "sim/experiment/track_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ex = sim::experiment;

namespace {
// Home (0,0), take-off at home, then north 1000 m, then east 1000 m: legs to items 1 and 2.
const std::vector<sim::Point2> kPlan{{0, 0}, {0, 0}, {1000, 0}, {1000, 1000}};
}  // namespace

TEST(TrackMetrics, KnownCrossTrackOnAStraightLeg) {
  // 10 samples 1 s apart flying north along the first leg, alternately 10 m and 30 m east of it:
  // RMS = sqrt((5 * 100 + 5 * 900) / 10) = sqrt(500) = 22.36 m, max 30 m, half the samples above
  // 20 m. Two climb-out samples (item 0) far off are left out.
  std::vector<ex::LegSample> track{{0.0, {0, 500}, 0}, {0.5, {0, 400}, 0}};
  for (int i = 0; i < 10; ++i) {
    track.push_back({1.0 + i, {100.0 + 50.0 * i, i % 2 == 0 ? 10.0 : -30.0}, 1});
  }
  const ex::TrackMetrics m = ex::track_metrics(track, kPlan, 1, {});
  EXPECT_EQ(m.samples, 10U);
  EXPECT_NEAR(m.rms_xtrack_m, std::sqrt(500.0), 1e-12);
  EXPECT_DOUBLE_EQ(m.max_xtrack_m, 30.0);
  EXPECT_DOUBLE_EQ(m.off_track_fraction, 0.5);
  EXPECT_TRUE(std::isnan(m.onset_deviation_m));
  EXPECT_EQ(m.onsets, 0U);
}

TEST(TrackMetrics, NearestOfTheLegsAroundTheCurrentItem) {
  // Flying to item 2 (the east leg) from (1000, 0) but 40 m north of it and still close to the
  // corner: the east leg is 40 m away; the previous (north) leg is nearer for a point south of
  // the corner. (1040, 500): 40 m from the east leg. (990, -15): 15 m from the north leg.
  const std::vector<ex::LegSample> track{{0, {1040, 500}, 2}, {1, {990, -15}, 2}};
  const ex::TrackMetrics m = ex::track_metrics(track, kPlan, 1, {});
  EXPECT_DOUBLE_EQ(m.max_xtrack_m, 40.0);
  EXPECT_NEAR(m.rms_xtrack_m, std::sqrt((1600.0 + 225.0) / 2.0), 1e-12);
}

TEST(TrackMetrics, OnsetDeviationIsTheMeanOfThePeaks) {
  // Cross-track 5 m except 25 m at t = 13 s and 12 m at t = 52 s. Onsets at 10 s and 50 s: the
  // peaks in [10, 20] and [50, 60] are 25 and 12 m: mean 18.5 m. An onset after the last sample
  // (at 200 s) has no window and is not counted.
  std::vector<ex::LegSample> track;
  for (int i = 0; i <= 100; ++i) {
    const double off = i == 13 ? 25.0 : i == 52 ? 12.0 : 5.0;
    track.push_back({static_cast<double>(i), {10.0 * i, off}, 1});
  }
  const std::vector<double> onsets{10.0, 50.0, 200.0};
  const ex::TrackMetrics m = ex::track_metrics(track, kPlan, 1, onsets);
  EXPECT_EQ(m.onsets, 2U);
  EXPECT_DOUBLE_EQ(m.onset_deviation_m, 18.5);
  EXPECT_NEAR(m.off_track_fraction, 1.0 / 101.0, 1e-12);
}

TEST(TrackMetrics, SegmentDistance) {
  EXPECT_DOUBLE_EQ(ex::segment_distance({5, 3}, {0, 0}, {10, 0}), 3.0);
  EXPECT_DOUBLE_EQ(ex::segment_distance({13, 4}, {0, 0}, {10, 0}), 5.0);  // beyond b: to b
  EXPECT_DOUBLE_EQ(ex::segment_distance({3, 4}, {0, 0}, {0, 0}), 5.0);    // degenerate leg
}
