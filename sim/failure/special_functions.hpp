// SPDX-License-Identifier: MIT
#pragma once
// The distribution functions the chain fit needs (double, host only): the Beta posterior's
// quantiles, the chi-square tail of the likelihood-ratio test, the normal quantile.

namespace sim {

/// Regularized incomplete beta I_x(a, b) for a, b > 0, x in [0, 1] (continued fraction).
double incomplete_beta(double a, double b, double x);

/// The q-quantile of Beta(a, b): the x with I_x(a, b) = q (Newton steps kept inside a bracket
/// that bisection shrinks, so it always converges).
double beta_quantile(double a, double b, double q);

/// Regularized upper incomplete gamma Q(s, x) = Gamma(s, x) / Gamma(s), s > 0, x >= 0.
double upper_incomplete_gamma(double s, double x);

/// P(X > x) for X chi-square with `df` > 0 degrees of freedom.
double chi_square_survival(double x, double df);

/// The q-quantile of the standard normal, 0 < q < 1 (bisection on erfc).
double normal_quantile(double q);

}  // namespace sim
