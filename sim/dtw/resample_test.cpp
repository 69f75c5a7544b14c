// SPDX-License-Identifier: MIT
#include "sim/dtw/resample.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using sim::Point2;

void expect_points(const std::vector<Point2>& got, const std::vector<Point2>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_NEAR(got[k].x, want[k].x, 1e-12) << k;
    EXPECT_NEAR(got[k].y, want[k].y, 1e-12) << k;
  }
}

TEST(Resample, LShapeAtEqualArcLength) {
  const std::vector<Point2> poly{{0, 0}, {10, 0}, {10, 10}};
  EXPECT_DOUBLE_EQ(sim::polyline_length(poly), 20.0);
  // 20 m in 4 gaps of 5 m; the corner is a sample.
  expect_points(sim::resample_by_arc_length(poly, 5), {{0, 0}, {5, 0}, {10, 0}, {10, 5}, {10, 10}});
  // 3 gaps of 20/3 m: the second sample is 10/3 m past the corner.
  expect_points(sim::resample_by_arc_length(poly, 4),
                {{0, 0}, {20.0 / 3.0, 0}, {10, 10.0 / 3.0}, {10, 10}});
}

TEST(Resample, IrregularVerticesOnALineBecomeEvenlySpaced) {
  const std::vector<Point2> poly{{0, 0}, {1, 0}, {1.5, 0}, {7, 0}, {7, 0}, {10, 0}};
  std::vector<Point2> want;
  for (int k = 0; k <= 10; ++k) want.push_back({static_cast<double>(k), 0});
  expect_points(sim::resample_by_arc_length(poly, 11), want);
}

TEST(Resample, DegenerateInputs) {
  expect_points(sim::resample_by_arc_length(std::vector<Point2>{{3, 4}}, 3),
                {{3, 4}, {3, 4}, {3, 4}});
  expect_points(sim::resample_by_arc_length(std::vector<Point2>{{3, 4}, {3, 4}}, 2),
                {{3, 4}, {3, 4}});
  expect_points(sim::resample_by_arc_length(std::vector<Point2>{{1, 1}, {5, 5}}, 1), {{1, 1}});
  // Down-sampling keeps both ends.
  const auto r =
      sim::resample_by_arc_length(std::vector<Point2>{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}, 2);
  expect_points(r, {{0, 0}, {4, 0}});
}

TEST(Resample, BadInputIsNamed) {
  auto message = [](const std::vector<Point2>& p, std::size_t n) {
    try {
      sim::resample_by_arc_length(p, n);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({}, 3), "resample: polyline is empty");
  EXPECT_EQ(message({{0, 0}}, 0), "resample: point count is 0");
  EXPECT_EQ(message({{0, 0}, {1, 0}, {std::numeric_limits<double>::infinity(), 0}}, 3),
            "resample: polyline vertex 2 is not finite");
}

}  // namespace
