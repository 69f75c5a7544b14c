// SPDX-License-Identifier: MIT
#include "sim/failure/special_functions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sim {
namespace {

constexpr double kTiny = 1e-300;
constexpr double kEps = 1e-15;
constexpr int kMaxIterations = 100000;

/// Continued fraction of I_x(a, b) (modified Lentz), converging for x < (a + 1) / (a + b + 2).
double beta_fraction(double a, double b, double x) {
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::fabs(d) < kTiny ? kTiny : d);
  double f = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const double dm = static_cast<double>(m);
    // Even term d_{2m}, then odd term d_{2m+1}.
    for (const double num :
         {dm * (b - dm) * x / ((a + 2.0 * dm - 1.0) * (a + 2.0 * dm)),
          -(a + dm) * (a + b + dm) * x / ((a + 2.0 * dm) * (a + 2.0 * dm + 1.0))}) {
      d = 1.0 + num * d;
      d = 1.0 / (std::fabs(d) < kTiny ? kTiny : d);
      c = 1.0 + num / c;
      if (std::fabs(c) < kTiny) c = kTiny;
      f *= c * d;
    }
    if (std::fabs(c * d - 1.0) < kEps) break;
  }
  return f;
}

double log_beta(double a, double b) {
  return std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b);
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(a * std::log(x) + b * std::log1p(-x) - log_beta(a, b));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;
}

double beta_quantile(double a, double b, double q) {
  if (q <= 0.0) return 0.0;
  if (q >= 1.0) return 1.0;
  double lo = 0.0;
  double hi = 1.0;
  double x = a / (a + b);  // the mean: near the answer for the large counts of a fit
  const double lb = log_beta(a, b);
  for (int i = 0; i < 300; ++i) {
    const double f = incomplete_beta(a, b, x) - q;
    if (f < 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    if (hi - lo < 1e-15 * std::max(1.0, x) || f == 0.0) break;
    const double pdf = std::exp((a - 1.0) * std::log(x) + (b - 1.0) * std::log1p(-x) - lb);
    double next = x - f / pdf;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (std::fabs(next - x) < 1e-16 * std::max(1e-300, x)) break;
    x = next;
  }
  return x;
}

double upper_incomplete_gamma(double s, double x) {
  if (x <= 0.0) return 1.0;
  const double log_front = s * std::log(x) - x - std::lgamma(s);
  if (x < s + 1.0) {
    // Series for the lower part P(s, x), then Q = 1 - P.
    double term = 1.0 / s;
    double sum = term;
    for (int n = 1; n <= kMaxIterations; ++n) {
      term *= x / (s + n);
      sum += term;
      if (std::fabs(term) < std::fabs(sum) * kEps) break;
    }
    return std::max(0.0, 1.0 - std::exp(log_front) * sum);
  }
  // Continued fraction for Q (modified Lentz).
  double b = x + 1.0 - s;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i <= kMaxIterations; ++i) {
    const double an = -i * (i - s);
    b += 2.0;
    d = an * d + b;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEps) break;
  }
  return std::exp(log_front) * h;
}

double chi_square_survival(double x, double df) {
  if (std::isinf(x)) return 0.0;
  return upper_incomplete_gamma(0.5 * df, 0.5 * x);
}

double normal_quantile(double q) {
  // Phi(z) = erfc(-z / sqrt 2) / 2 is increasing in z.
  double lo = -40.0;
  double hi = 40.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (0.5 * std::erfc(-mid / std::sqrt(2.0)) < q) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

}  // namespace sim
