// SPDX-License-Identifier: MIT
#include "sim/dtw/dtw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using sim::Point2;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The textbook DTW, full (n+1) x (m+1) matrix, written from the definition in dtw.hpp.
struct Textbook {
  double distance = kInf;
  std::size_t path_length = 0;
};

bool allowed(long i, long j, long n, long m, std::size_t w) {
  if (w == sim::kNoWindow) return true;
  return std::labs(i * (m - 1) - j * (n - 1)) <= static_cast<long>(w) * std::max(n - 1, m - 1);
}

Textbook textbook(const std::vector<Point2>& a, const std::vector<Point2>& b,
                  std::size_t w = sim::kNoWindow) {
  const long n = static_cast<long>(a.size());
  const long m = static_cast<long>(b.size());
  std::vector<std::vector<double>> D(n + 1, std::vector<double>(m + 1, kInf));
  std::vector<std::vector<std::size_t>> L(n + 1, std::vector<std::size_t>(m + 1, 0));
  D[0][0] = 0.0;
  for (long i = 1; i <= n; ++i) {
    for (long j = 1; j <= m; ++j) {
      if (!allowed(i - 1, j - 1, n, m, w)) continue;
      const double c = std::sqrt((a[i - 1].x - b[j - 1].x) * (a[i - 1].x - b[j - 1].x) +
                                 (a[i - 1].y - b[j - 1].y) * (a[i - 1].y - b[j - 1].y));
      // Same tie order as documented: diagonal, then (i-1, j), then (i, j-1).
      double best = D[i - 1][j - 1];
      std::size_t len = L[i - 1][j - 1];
      if (D[i - 1][j] < best) {
        best = D[i - 1][j];
        len = L[i - 1][j];
      }
      if (D[i][j - 1] < best) {
        best = D[i][j - 1];
        len = L[i][j - 1];
      }
      D[i][j] = c + best;
      L[i][j] = len + 1;
    }
  }
  return {D[n][m], L[n][m]};
}

std::vector<Point2> random_track(std::size_t n, std::mt19937_64& rng, double scale = 100.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Point2> t(n);
  for (auto& p : t) p = {u(rng), u(rng)};
  return t;
}

std::vector<sim::DtwKernel> kernels() {
  std::vector<sim::DtwKernel> ks;
  for (auto k : {sim::DtwKernel::Portable, sim::DtwKernel::Avx2, sim::DtwKernel::Avx512}) {
    if (sim::dtw_kernel_available(k)) ks.push_back(k);
  }
  return ks;
}

TEST(Dtw, HandWorkedExample) {
  // c = [[0, 2], [1, 1], [2, 0]]; D = [[0, 2], [1, 1], [3, 1]]; path (0,0) (1,0) (2,1).
  const std::vector<Point2> a{{0, 0}, {1, 0}, {2, 0}};
  const std::vector<Point2> b{{0, 0}, {2, 0}};
  const auto r = sim::dtw(a, b);
  EXPECT_DOUBLE_EQ(r.distance_m, 1.0);
  EXPECT_EQ(r.path_length, 3U);
  EXPECT_DOUBLE_EQ(r.mean_deviation_m(), 1.0 / 3.0);
  const auto p = sim::dtw_path(a, b);
  ASSERT_EQ(p.path.size(), 3U);
  EXPECT_EQ(p.path[1].i, 1U);
  EXPECT_EQ(p.path[1].j, 0U);
}

TEST(Dtw, IdenticalTracksCostNothing) {
  std::mt19937_64 rng(3);
  const auto a = random_track(500, rng);
  const auto r = sim::dtw(a, a);
  EXPECT_EQ(r.distance_m, 0.0);
  EXPECT_EQ(r.path_length, 500U);  // the diagonal
}

TEST(Dtw, EqualsTextbookForRandomSeriesLengthsWindowsAndKernels) {
  std::mt19937_64 rng(20261213);
  struct Case {
    std::size_t n, m;
  };
  const Case cases[] = {{1, 1},   {1, 7},    {7, 1},    {2, 3},     {17, 17},
                        {64, 65}, {100, 73}, {73, 100}, {257, 300}, {600, 600}};
  const std::size_t windows[] = {0, 1, 2, 5, 17, 60, sim::kNoWindow};
  int compared = 0;
  for (const auto& c : cases) {
    const auto a = random_track(c.n, rng);
    const auto b = random_track(c.m, rng);
    for (std::size_t w : windows) {
      if (w == 0 && c.n != c.m) continue;
      const Textbook want = textbook(a, b, w);
      ASSERT_TRUE(std::isfinite(want.distance)) << c.n << "x" << c.m << " w " << w;
      for (auto k : kernels()) {
        for (bool with_len : {false, true}) {
          sim::DtwOptions o;
          o.window = w;
          o.kernel = k;
          o.path_length = with_len;
          const auto got = sim::dtw(a, b, o);
          EXPECT_NEAR(got.distance_m, want.distance, 1e-9 * want.distance)
              << c.n << "x" << c.m << " w " << w << " kernel " << sim::to_string(k);
          if (with_len) {
            EXPECT_EQ(got.path_length, want.path_length) << c.n << "x" << c.m << " w " << w;
          } else {
            EXPECT_EQ(got.path_length, 0U);
          }
          ++compared;
        }
      }
      const auto p = sim::dtw_path(a, b, w);
      EXPECT_NEAR(p.result.distance_m, want.distance, 1e-9 * want.distance)
          << c.n << "x" << c.m << " w " << w;
      EXPECT_EQ(p.result.path_length, want.path_length);
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(Dtw, StripBoundariesDoNotChangeTheResult) {
  std::mt19937_64 rng(77);
  struct Case {
    std::size_t n, m, w;
  };
  const Case cases[] = {{1, 5, sim::kNoWindow},
                        {5, 1, sim::kNoWindow},
                        {9, 9, 0},
                        {9, 9, 2},
                        {33, 20, 3},
                        {20, 33, 3},
                        {50, 61, sim::kNoWindow},
                        {64, 64, 5}};
  for (const auto& c : cases) {
    const auto a = random_track(c.n, rng);
    const auto b = random_track(c.m, rng);
    const Textbook want = textbook(a, b, c.w);
    for (std::size_t strip : {1U, 2U, 3U, 7U, 8U, 64U, 1000U}) {
      for (auto k : kernels()) {
        sim::DtwOptions o;
        o.window = c.w;
        o.kernel = k;
        o.strip_rows = strip;
        const auto got = sim::dtw(a, b, o);
        EXPECT_NEAR(got.distance_m, want.distance, 1e-9 * want.distance)
            << c.n << "x" << c.m << " w " << c.w << " strip " << strip << " " << sim::to_string(k);
        EXPECT_EQ(got.path_length, want.path_length) << c.n << "x" << c.m << " strip " << strip;
      }
    }
  }
}

TEST(Dtw, KernelsAgreeOnLongTrack) {
  std::mt19937_64 rng(11);
  const auto a = random_track(3000, rng);
  const auto b = random_track(2500, rng);
  const Textbook want = textbook(a, b, 300);
  for (auto k : kernels()) {
    sim::DtwOptions o;
    o.kernel = k;
    o.window = 300;
    EXPECT_NEAR(sim::dtw(a, b, o).distance_m, want.distance, 1e-9 * want.distance)
        << sim::to_string(k);
  }
}

TEST(Dtw, WindowSemantics) {
  std::mt19937_64 rng(5);
  const auto a = random_track(40, rng);
  const auto b = random_track(40, rng);
  // w = 0 with equal lengths: only the diagonal, DTW = sum_i |a_i - b_i|, |pi| = n.
  double diag = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) diag += std::hypot(a[i].x - b[i].x, a[i].y - b[i].y);
  sim::DtwOptions o;
  o.window = 0;
  const auto r0 = sim::dtw(a, b, o);
  EXPECT_NEAR(r0.distance_m, diag, 1e-12 * diag);
  EXPECT_EQ(r0.path_length, 40U);
  // Wider windows can only find cheaper paths; window >= n is the exact DTW.
  double prev = r0.distance_m;
  for (std::size_t w : {1U, 2U, 4U, 8U, 16U, 39U}) {
    o.window = w;
    const double d = sim::dtw(a, b, o).distance_m;
    EXPECT_LE(d, prev) << w;
    prev = d;
  }
  o.window = 40;
  EXPECT_EQ(sim::dtw(a, b, o).distance_m, sim::dtw(a, b).distance_m);
  // The path of a windowed DTW stays inside the band |i - j| <= w.
  const auto p = sim::dtw_path(a, b, 3);
  for (const auto& s : p.path)
    EXPECT_LE(std::abs(static_cast<int>(s.i) - static_cast<int>(s.j)), 3);
}

TEST(Dtw, PathIsValid) {
  std::mt19937_64 rng(9);
  for (auto [n, m, w] : {std::tuple<std::size_t, std::size_t, std::size_t>{50, 80, sim::kNoWindow},
                         {80, 50, 6},
                         {120, 120, 10},
                         {1, 9, sim::kNoWindow},
                         {9, 1, sim::kNoWindow}}) {
    const auto a = random_track(n, rng);
    const auto b = random_track(m, rng);
    const auto p = sim::dtw_path(a, b, w);
    ASSERT_FALSE(p.path.empty());
    EXPECT_EQ(p.path.front().i, 0U);
    EXPECT_EQ(p.path.front().j, 0U);
    EXPECT_EQ(p.path.back().i, n - 1);
    EXPECT_EQ(p.path.back().j, m - 1);
    EXPECT_GE(p.path.size(), std::max(n, m));
    EXPECT_LE(p.path.size(), n + m - 1);
    double sum = std::hypot(a[0].x - b[0].x, a[0].y - b[0].y);
    for (std::size_t k = 1; k < p.path.size(); ++k) {
      const auto di = p.path[k].i - p.path[k - 1].i;  // unsigned: a backwards step would wrap huge
      const auto dj = p.path[k].j - p.path[k - 1].j;
      EXPECT_LE(di, 1U) << k;
      EXPECT_LE(dj, 1U) << k;
      EXPECT_GE(di + dj, 1U) << k;
      sum += std::hypot(a[p.path[k].i].x - b[p.path[k].j].x, a[p.path[k].i].y - b[p.path[k].j].y);
    }
    // The path's own cost is the DTW.
    EXPECT_NEAR(sum, p.result.distance_m, 1e-9 * p.result.distance_m);
  }
}

TEST(Dtw, BadInputIsNamed) {
  const std::vector<Point2> empty;
  const std::vector<Point2> one{{0, 0}};
  const std::vector<Point2> two{{0, 0}, {1, 1}};
  const std::vector<Point2> bad{{0, 0}, {std::nan(""), 1}};
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([&] { sim::dtw(empty, one); }), "dtw: track a is empty");
  EXPECT_EQ(message([&] { sim::dtw(one, empty); }), "dtw: track b is empty");
  EXPECT_EQ(message([&] { sim::dtw(one, bad); }), "dtw: track b point 1 is not finite");
  sim::DtwOptions o;
  o.window = 0;
  EXPECT_NE(message([&] { sim::dtw(one, two, o); }).find("window 0 needs tracks of equal length"),
            std::string::npos);
  EXPECT_NE(message([&] { sim::dtw_path(one, two, 0); }).find("window 0"), std::string::npos);
}

}  // namespace
