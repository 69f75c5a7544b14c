// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <span>

namespace sim {

/// Summary of a sample (e.g. the DTW of every flight of one configuration).
struct SampleSummary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  ///< sample standard deviation (n - 1 in the denominator); NaN for n < 2
  double min = 0.0;
  double q1 = 0.0;  ///< 25th percentile
  double median = 0.0;
  double q3 = 0.0;  ///< 75th percentile
  double max = 0.0;
};

/// Percentiles interpolate linearly between order statistics at rank p (n - 1) (Hyndman-Fan type 7,
/// numpy's and R's default). Every field but n is NaN for an empty sample. Non-finite values are
/// rejected with std::invalid_argument naming the index (a crashed flight has no DTW: count it
/// apart).
SampleSummary summarize(std::span<const double> values);

/// The p-quantile (0 <= p <= 1) of already sorted values, type 7.
double quantile_sorted(std::span<const double> sorted, double p);

}  // namespace sim
