// SPDX-License-Identifier: MIT
#include "sim/experiment/paired_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "shared/failure/split_mix64.hpp"
#include "sim/dtw/statistics.hpp"

namespace sim::experiment {

WilcoxonResult wilcoxon_signed_rank(std::span<const double> differences) {
  std::vector<double> d;
  for (const double v : differences) {
    if (v != 0.0) d.push_back(v);
  }
  WilcoxonResult r;
  r.n = d.size();
  if (d.empty()) return r;
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::fabs(d[a]) < std::fabs(d[b]); });
  // Doubled ranks are integers even with ties (the mean of ranks i+1 .. j is (i + j + 1) / 2).
  std::vector<std::uint64_t> rank2(d.size());
  std::vector<std::uint64_t> tie_sizes;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && std::fabs(d[order[j]]) == std::fabs(d[order[i]])) ++j;
    for (std::size_t k = i; k < j; ++k) rank2[order[k]] = i + j + 1;
    tie_sizes.push_back(j - i);
    i = j;
  }
  std::uint64_t w2 = 0;
  std::uint64_t total2 = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    total2 += rank2[i];
    if (d[i] > 0.0) w2 += rank2[i];
  }
  r.w_plus = static_cast<double>(w2) / 2.0;
  const double n = static_cast<double>(d.size());
  if (d.size() <= kWilcoxonExactMax) {
    // P(W+ = s) over the 2^n equally likely sign assignments, one rank at a time (in doubled
    // units).
    std::vector<double> p(total2 + 1, 0.0);
    p[0] = 1.0;
    std::uint64_t reach = 0;
    for (const std::uint64_t rk : rank2) {
      reach += rk;
      for (std::uint64_t s = reach + 1; s-- > 0;) p[s] = 0.5 * (p[s] + (s >= rk ? p[s - rk] : 0.0));
    }
    double le = 0.0;
    double ge = 0.0;
    for (std::uint64_t s = 0; s <= total2; ++s) {
      if (s <= w2) le += p[s];
      if (s >= w2) ge += p[s];
    }
    r.p_value = std::min(1.0, 2.0 * std::min(le, ge));
    r.exact = true;
    return r;
  }
  double tie = 0.0;
  for (const std::uint64_t t : tie_sizes) tie += static_cast<double>(t * t * t - t);
  const double mean = n * (n + 1.0) / 4.0;
  const double var = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie / 48.0;
  const double z = (std::fabs(r.w_plus - mean) - 0.5) / std::sqrt(var);  // continuity correction
  r.p_value = std::min(1.0, std::erfc(std::max(0.0, z) / std::sqrt(2.0)));
  r.exact = false;
  return r;
}

Interval bootstrap_mean_ci95(std::span<const double> sample, std::size_t resamples,
                             std::uint64_t seed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (sample.empty() || resamples == 0) return {nan, nan};
  const std::size_t n = sample.size();
  fc::SplitMix64 rng(seed);
  std::vector<double> means(resamples);
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      // Index = floor(u * n) for a uniform 64-bit u: unbiased to 2^-64 and the same everywhere.
      const auto idx =
          static_cast<std::size_t>((static_cast<unsigned __int128>(rng.next()) * n) >> 64);
      sum += sample[idx];
    }
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {quantile_sorted(means, 0.025), quantile_sorted(means, 0.975)};
}

}  // namespace sim::experiment
