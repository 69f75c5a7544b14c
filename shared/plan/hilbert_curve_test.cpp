// SPDX-License-Identifier: MIT
#include "shared/plan/hilbert_curve.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

namespace {

std::vector<fc::PlanPoint> curve(int order) {
  std::vector<fc::PlanPoint> pts(fc::hilbert_point_count(order));
  EXPECT_EQ(fc::hilbert_curve(order, pts), pts.size());
  return pts;
}

TEST(HilbertCurve, PointCountIsFourToTheOrder) {
  EXPECT_EQ(fc::hilbert_point_count(1), 4U);
  EXPECT_EQ(fc::hilbert_point_count(2), 16U);
  EXPECT_EQ(fc::hilbert_point_count(3), 64U);
  EXPECT_EQ(fc::hilbert_point_count(4), 256U);
  EXPECT_EQ(fc::hilbert_point_count(0), 0U);
  EXPECT_EQ(fc::hilbert_point_count(fc::kHilbertMaxOrder + 1), 0U);
}

TEST(HilbertCurve, OrderOneFromTheRecursion) {
  // z = 0, w = 0: z = [-a, -b, a, b]/2.
  const auto p = curve(1);
  const std::array<std::pair<float, float>, 4> want{
      {{-0.5F, -0.5F}, {-0.5F, 0.5F}, {0.5F, 0.5F}, {0.5F, -0.5F}}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(p[i].x, want[i].first) << i;
    EXPECT_EQ(p[i].y, want[i].second) << i;
  }
}

TEST(HilbertCurve, OrderTwoFromTheRecursion) {
  // Blocks (w-a)/2, (z-b)/2, (z+a)/2, (b-w)/2 of the order-1 curve, with w = (y, x), worked by
  // hand.
  const std::array<std::pair<float, float>, 16> want{{{-0.75F, -0.75F},
                                                      {-0.25F, -0.75F},
                                                      {-0.25F, -0.25F},
                                                      {-0.75F, -0.25F},
                                                      {-0.75F, 0.25F},
                                                      {-0.75F, 0.75F},
                                                      {-0.25F, 0.75F},
                                                      {-0.25F, 0.25F},
                                                      {0.25F, 0.25F},
                                                      {0.25F, 0.75F},
                                                      {0.75F, 0.75F},
                                                      {0.75F, 0.25F},
                                                      {0.75F, -0.25F},
                                                      {0.25F, -0.25F},
                                                      {0.25F, -0.75F},
                                                      {0.75F, -0.75F}}};
  const auto p = curve(2);
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(p[i].x, want[i].first) << i;
    EXPECT_EQ(p[i].y, want[i].second) << i;
  }
}

TEST(HilbertCurve, UnitStepAdjacencyAndCellCentres) {
  for (int order = 1; order <= 6; ++order) {
    const auto p = curve(order);
    const float cells = std::ldexp(1.0F, order);  // 2^n cells per side
    const float step = 2.0F / cells;
    std::set<std::pair<int, int>> seen;
    for (std::size_t i = 0; i < p.size(); ++i) {
      // On the grid of cell centres: (x + 1) / step - 0.5 is an integer in [0, 2^n).
      const float cx = (p[i].x + 1.0F) / step - 0.5F;
      const float cy = (p[i].y + 1.0F) / step - 0.5F;
      ASSERT_EQ(cx, std::round(cx)) << "order " << order << " point " << i;
      ASSERT_EQ(cy, std::round(cy)) << "order " << order << " point " << i;
      ASSERT_GE(cx, 0.0F);
      ASSERT_LT(cx, cells);
      ASSERT_GE(cy, 0.0F);
      ASSERT_LT(cy, cells);
      seen.insert({static_cast<int>(cx), static_cast<int>(cy)});
      if (i > 0) {
        const float dx = std::fabs(p[i].x - p[i - 1].x);
        const float dy = std::fabs(p[i].y - p[i - 1].y);
        ASSERT_TRUE((dx == step && dy == 0.0F) || (dx == 0.0F && dy == step))
            << "order " << order << " step " << i << ": " << dx << ", " << dy;
      }
    }
    EXPECT_EQ(seen.size(), p.size()) << "every cell visited once, order " << order;
    // Starts in the lower-left cell, ends in the lower-right cell.
    EXPECT_EQ(p.front().x, -1.0F + 0.5F * step);
    EXPECT_EQ(p.front().y, -1.0F + 0.5F * step);
    EXPECT_EQ(p.back().x, 1.0F - 0.5F * step);
    EXPECT_EQ(p.back().y, -1.0F + 0.5F * step);
  }
}

TEST(HilbertCurve, RejectsBadOrderAndShortBuffer) {
  std::array<fc::PlanPoint, 15> small{};
  small[0] = {7.0F, 7.0F};
  EXPECT_EQ(fc::hilbert_curve(2, small), 0U);
  EXPECT_EQ(small[0].x, 7.0F) << "nothing written on failure";
  EXPECT_EQ(fc::hilbert_curve(0, small), 0U);
  EXPECT_EQ(fc::hilbert_curve(-1, small), 0U);
}

}  // namespace
