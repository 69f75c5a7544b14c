// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace sim::experiment {

/// Wilcoxon signed-rank test of paired differences against a median of 0, two-sided.
/// Zeros are dropped (Wilcoxon's rule: a pair with no difference carries no sign); tied |d| get
/// the mean of their ranks. The p-value is exact (the null distribution of W+ enumerated over
/// every sign assignment of the ranks actually present, ties included) for up to kExactMax
/// non-zero differences, and the normal approximation with the tie correction beyond.
struct WilcoxonResult {
  std::size_t n = 0;     ///< non-zero differences used
  double w_plus = 0.0;   ///< sum of the ranks of the positive differences
  double p_value = 1.0;  ///< two-sided: min(1, 2 min(P(W+ <= w), P(W+ >= w))); 1 when n = 0
  bool exact = true;
};
inline constexpr std::size_t kWilcoxonExactMax = 200;
WilcoxonResult wilcoxon_signed_rank(std::span<const double> differences);

/// Percentile bootstrap of the mean: `resamples` resamples with replacement drawn from a
/// splitmix64 stream started at `seed` (so the interval is the same on every run and machine),
/// and the 2.5 % and 97.5 % quantiles (type 7) of the resampled means. NaN for an empty sample.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};
inline constexpr std::size_t kBootstrapResamples = 10000;
inline constexpr std::uint64_t kBootstrapSeed = 20231;
Interval bootstrap_mean_ci95(std::span<const double> sample,
                             std::size_t resamples = kBootstrapResamples,
                             std::uint64_t seed = kBootstrapSeed);

}  // namespace sim::experiment
