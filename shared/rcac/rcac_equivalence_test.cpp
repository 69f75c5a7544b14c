// SPDX-License-Identifier: MIT
// The recursive rho equals the minimiser of the retrospective batch cost (shared/rcac/README.md),
// which this test solves itself from the normal equations in double precision:
//   J_k(rho) = sum_{n=0..k} lambda^{k-n} [R_e ehat_n(rho)^2 + R_u (gamma_n rho)^2]
//            + lambda^{k+1} (rho - rho0)^T P0^-1 (rho - rho0),
//   ehat_n(rho) = e_n + sigma (gamma_{n-1} rho - u_{n-1}),
// so  A rho = b  with  A = lambda^{k+1} P0^-1 + sum lambda^{k-n} (R_e g_{n-1}^T g_{n-1}
//                                                             + R_u g_n^T g_n),
//                      b = lambda^{k+1} P0^-1 rho0 - sum lambda^{k-n} R_e sigma g_{n-1}^T
//                                                    (e_n - sigma u_{n-1}).
// The regressor g_n = [e_{n-1}, nu_{n-1}, e_{n-1} - e_{n-2}, r_n] is rebuilt here from the raw
// data by the paper's definition; the channel's outputs u_n enter only as recorded data.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "shared/rcac/rcac_channel.hpp"

namespace {

using V4 = Eigen::Matrix<double, 4, 1>;
using M4 = Eigen::Matrix<double, 4, 4>;

struct Sample {
  double e, r;
};

std::vector<Sample> excited_data(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  std::vector<Sample> d(static_cast<std::size_t>(n));
  for (auto& s : d) s = {nd(rng), nd(rng)};
  return d;
}

/// Batch minimiser of J_k for every k, compared with the recursive channel after each tick.
/// Returns the worst relative error ||rho_rec - rho_batch|| / ||rho_batch||.
/// Which cost the batch minimises: ours (shared/rcac/README.md), or the paper's printed one, whose
/// R_u term has only the latest gamma_k (used to show the check can tell the two apart).
enum class BatchCost { Spec, PaperPrintedRu };

template <typename Scalar>
double worst_relative_error(const fc::RcacChannelConfig<Scalar>& cfg, const std::vector<Sample>& d,
                            double dt, BatchCost cost = BatchCost::Spec) {
  fc::RcacChannel<Scalar> ch(cfg);
  const double sigma = cfg.sigma;
  const double lam = static_cast<double>(cfg.lambda);
  const double re = static_cast<double>(cfg.r_e);
  const double ru = static_cast<double>(cfg.r_u);
  const double p0inv = 1.0 / static_cast<double>(cfg.p0);
  V4 rho0;
  for (int i = 0; i < 4; ++i) rho0(i) = static_cast<double>(cfg.rho0[static_cast<std::size_t>(i)]);
  V4 mask;
  for (int i = 0; i < 4; ++i) mask(i) = ((cfg.terms >> i) & 1U) != 0U ? 1.0 : 0.0;

  M4 sum_a = M4::Zero();   // R_e part of A, already discounted to step k
  M4 sum_ru = M4::Zero();  // R_u part of A
  V4 sum_b = V4::Zero();
  double prior_w = 1.0;  // lambda^{k+1}
  double e1 = 0, e2 = 0, nu1 = 0, u1 = 0;
  V4 g1 = V4::Zero();
  double worst = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    // The data the batch sees is the data the channel sees (float data rounded once).
    const double e = static_cast<double>(static_cast<Scalar>(d[k].e));
    const double r = static_cast<double>(static_cast<Scalar>(d[k].r));
    const double u = static_cast<double>(
        ch.step(static_cast<Scalar>(e), static_cast<Scalar>(r), static_cast<Scalar>(dt), true));
    V4 g;
    g << e1, nu1, e1 - e2, r;
    g = g.cwiseProduct(mask);

    sum_a *= lam;
    sum_b *= lam;
    prior_w *= lam;
    sum_a += re * g1 * g1.transpose();
    sum_b -= re * sigma * g1 * (e - sigma * u1);
    sum_ru = lam * sum_ru + ru * g * g.transpose();
    const M4 ru_part = cost == BatchCost::Spec ? sum_ru : M4(ru * g * g.transpose());
    const M4 a = prior_w * p0inv * M4::Identity() + sum_a + ru_part;
    const V4 b = prior_w * p0inv * rho0 + sum_b;
    const V4 rho_batch = a.ldlt().solve(b);

    V4 rho_rec;
    for (int i = 0; i < 4; ++i) rho_rec(i) = static_cast<double>(ch.rho()(i));
    const double rel = (rho_rec - rho_batch).norm() / std::max(rho_batch.norm(), 1e-12);
    worst = std::max(worst, rel);

    e2 = e1;
    e1 = e;
    nu1 = nu1 + e * static_cast<double>(static_cast<Scalar>(dt));
    g1 = g;
    u1 = u;
  }
  return worst;
}

template <typename Scalar>
fc::RcacChannelConfig<Scalar> generic_config() {
  fc::RcacChannelConfig<Scalar> c;
  c.p0 = Scalar(0.5);
  c.r_e = Scalar(1);
  c.r_u = Scalar(0.1);
  c.rho0 = {Scalar(0.1), Scalar(-0.2), Scalar(0.05), Scalar(0.3)};
  c.u_max = Scalar(1e6);  // the bounds are not part of the cost: keep them out of the way
  c.nu_max = Scalar(1e6);
  return c;
}

constexpr int kSteps = 500;
constexpr double kDt = 0.05;
constexpr double kDoubleTol = 1e-9;
// Float: stated tolerance 1e-5 relative; measured worst 6.6e-7 (symmetric form, two rank-one
// steps) and 4.5e-7
// (Joseph form) on this data set.
constexpr double kFloatTol = 1e-5;

TEST(RcacEquivalence, DoubleMatchesBatchMinimiserEveryStep) {
  const double worst = worst_relative_error(generic_config<double>(), excited_data(1, kSteps), kDt);
  std::printf("double, symmetric form: worst relative error %.3g\n", worst);
  EXPECT_LT(worst, kDoubleTol);
}

TEST(RcacEquivalence, DoubleJosephFormMatches) {
  auto c = generic_config<double>();
  c.covariance = fc::RcacCovarianceForm::Joseph;
  const double worst = worst_relative_error(c, excited_data(2, kSteps), kDt);
  std::printf("double, Joseph form: worst relative error %.3g\n", worst);
  EXPECT_LT(worst, kDoubleTol);
}

TEST(RcacEquivalence, DoublePaperAngleAndRateDefaultsMatch) {
  auto c = generic_config<double>();
  c.p0 = 1.0;  // angle loops
  c.r_u = 0.001;
  EXPECT_LT(worst_relative_error(c, excited_data(3, kSteps), kDt), kDoubleTol);
  c.p0 = 1e-4;  // rate loops
  c.r_u = 0.1;
  EXPECT_LT(worst_relative_error(c, excited_data(4, kSteps), kDt), kDoubleTol);
}

TEST(RcacEquivalence, DoubleNoControlWeightAndSubsetOfTermsMatch) {
  auto c = generic_config<double>();
  c.r_u = 0.0;
  EXPECT_LT(worst_relative_error(c, excited_data(5, kSteps), kDt), kDoubleTol);
  c = generic_config<double>();
  c.terms = fc::kRcacPiTerms;
  c.sigma = 1;
  EXPECT_LT(worst_relative_error(c, excited_data(6, kSteps), kDt), kDoubleTol);
}

TEST(RcacEquivalence, DoubleWithForgettingMatchesDiscountedCost) {
  auto c = generic_config<double>();
  c.lambda = 0.99;
  c.r_u = 1.0;  // strong first-step excitation keeps trace(P) under the wind-up bound
  const double worst = worst_relative_error(c, excited_data(7, kSteps), kDt);
  std::printf("double, lambda 0.99: worst relative error %.3g\n", worst);
  EXPECT_LT(worst, kDoubleTol);
}

TEST(RcacEquivalence, FloatMatchesBatchMinimiserWithinStatedTolerance) {
  const double sym = worst_relative_error(generic_config<float>(), excited_data(1, kSteps), kDt);
  auto c = generic_config<float>();
  c.covariance = fc::RcacCovarianceForm::Joseph;
  const double jos = worst_relative_error(c, excited_data(1, kSteps), kDt);
  std::printf("float: worst relative error symmetric %.3g, Joseph %.3g (tolerance %.1g)\n", sym,
              jos, kFloatTol);
  EXPECT_LT(sym, kFloatTol);
  EXPECT_LT(jos, kFloatTol);
}

// The check can fail: against the paper's printed cost (R_u on the latest gamma_k only) the
// recursion is far off, and so is a channel run with the wrong filter sign.
TEST(RcacEquivalence, CheckTellsCostsAndSignsApart) {
  const auto d = excited_data(8, kSteps);
  EXPECT_GT(worst_relative_error(generic_config<double>(), d, kDt, BatchCost::PaperPrintedRu),
            1e-3);
  auto wrong = generic_config<double>();
  wrong.sigma = 1;  // the batch below still uses sigma = -1
  fc::RcacChannel<double> a(generic_config<double>());
  fc::RcacChannel<double> b(wrong);
  for (const auto& s : d) {
    (void)a.step(s.e, s.r, kDt, true);
    (void)b.step(s.e, s.r, kDt, true);
  }
  EXPECT_GT((a.rho() - b.rho()).norm(), 1e-3 * a.rho().norm());
}

}  // namespace
