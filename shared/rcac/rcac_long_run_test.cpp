// SPDX-License-Identifier: MIT
// Long runs in float: 10^6 noisy steps keep P symmetric positive definite and finite and rho
// bounded; float and double channels fed the same 10^5 samples stay within a stated tolerance.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "shared/rcac/rcac_channel.hpp"

namespace {

/// Noisy, slowly varying loop data: a setpoint that steps every 2 s, an error that decays after
/// each step plus sensor noise, at 250 Hz.
class NoisyLoopData {
 public:
  explicit NoisyLoopData(unsigned seed, double noise) : rng_(seed), noise_(0.0, noise) {}
  void next(double& e, double& r) {
    if (k_ % 500 == 0) {
      r_ = step_(rng_);
      err_ = r_ - r_prev_;
      r_prev_ = r_;
    }
    err_ *= 0.99;
    e = err_ + noise_(rng_);
    r = r_;
    ++k_;
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
  std::uniform_real_distribution<double> step_{-0.5, 0.5};
  long k_ = 0;
  double r_ = 0.0, r_prev_ = 0.0, err_ = 0.0;
};

struct Health {
  bool symmetric = true, finite = true, positive_definite = true;
  double min_eig = std::numeric_limits<double>::infinity(), max_rho = 0.0, max_trace = 0.0;
};

void check(const fc::RcacChannel<float>& ch, Health& h) {
  const auto& p = ch.covariance();
  h.symmetric = h.symmetric && (p == p.transpose());
  h.finite = h.finite && p.allFinite() && ch.rho().allFinite();
  const Eigen::Matrix4d pd = p.cast<double>();
  h.positive_definite = h.positive_definite && pd.llt().info() == Eigen::Success;
  const double e0 = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(pd).eigenvalues()(0);
  h.min_eig = std::min(h.min_eig, e0);
  h.positive_definite = h.positive_definite && e0 > 0.0;
  h.max_rho = std::max(h.max_rho, static_cast<double>(ch.rho().cwiseAbs().maxCoeff()));
  h.max_trace = std::max(h.max_trace, static_cast<double>(p.trace()));
}

struct LongCase {
  const char* name;
  float p0, r_u, lambda;
  fc::RcacCovarianceForm form;
};

class RcacLongRun : public ::testing::TestWithParam<LongCase> {};

TEST_P(RcacLongRun, MillionFloatStepsKeepCovarianceHealthy) {
  const LongCase& lc = GetParam();
  fc::RcacChannelConfig<float> c;
  c.p0 = lc.p0;
  c.r_u = lc.r_u;
  c.lambda = lc.lambda;
  c.covariance = lc.form;
  fc::RcacChannel<float> ch(c);
  NoisyLoopData data(7, 0.02);
  Health h;
  constexpr int kSteps = 1'000'000;
  constexpr int kCheckEvery = 1000;
  for (int k = 0; k < kSteps; ++k) {
    double e = 0.0, r = 0.0;
    data.next(e, r);
    // Every 100 s the loop goes quiet for 20 s (no excitation): the forgetting wind-up case.
    if ((k / 5000) % 25 == 24) e = r = 0.0;
    const float u = ch.step(static_cast<float>(e), static_cast<float>(r), 0.004F, true);
    ASSERT_TRUE(std::isfinite(u)) << "step " << k;
    if (k % kCheckEvery == 0) check(ch, h);
  }
  check(ch, h);
  std::printf("%s: min eig(P) %.3g, max trace(P) %.3g (trace P0 %.3g), max |rho| %.3g, resets %u\n",
              lc.name, h.min_eig, h.max_trace, 4.0 * static_cast<double>(lc.p0), h.max_rho,
              ch.resets());
  EXPECT_TRUE(h.symmetric);
  EXPECT_TRUE(h.finite);
  EXPECT_TRUE(h.positive_definite);
  EXPECT_EQ(ch.resets(), 0U);
  EXPECT_LE(h.max_trace, 4.0 * static_cast<double>(lc.p0) * (1.0 + 1e-5));  // never above P0's
  EXPECT_LT(h.max_rho, 100.0);
}

INSTANTIATE_TEST_SUITE_P(
    Configs, RcacLongRun,
    ::testing::Values(
        LongCase{"angle_defaults", 1.0F, 0.001F, 1.0F, fc::RcacCovarianceForm::Symmetric},
        LongCase{"rate_defaults", 1e-4F, 0.1F, 1.0F, fc::RcacCovarianceForm::Symmetric},
        LongCase{"angle_forgetting", 1.0F, 0.001F, 0.999F, fc::RcacCovarianceForm::Symmetric},
        LongCase{"angle_joseph", 1.0F, 0.001F, 1.0F, fc::RcacCovarianceForm::Joseph}),
    [](const ::testing::TestParamInfo<LongCase>& p) { return std::string(p.param.name); });

// Float vs double over 10^5 steps of the same data. Stated tolerance: every rho component
// within 1e-3 absolute + 1e-3 relative of the double one, and u within 1e-3 + 1e-3 |u|.
TEST(RcacLongRun, FloatTracksDoubleOver1e5Steps) {
  for (const float p0 : {1.0F, 1e-4F}) {
    fc::RcacChannelConfig<float> cf;
    cf.p0 = p0;
    cf.r_u = p0 > 0.5F ? 0.001F : 0.1F;
    fc::RcacChannelConfig<double> cd;
    cd.p0 = static_cast<double>(cf.p0);
    cd.r_u = static_cast<double>(cf.r_u);
    fc::RcacChannel<float> f(cf);
    fc::RcacChannel<double> d(cd);
    NoisyLoopData data(11, 0.02);
    double worst_rho = 0.0, worst_u = 0.0;
    for (int k = 0; k < 100'000; ++k) {
      double e = 0.0, r = 0.0;
      data.next(e, r);
      const auto ef = static_cast<float>(e), rf = static_cast<float>(r);
      const float uf = f.step(ef, rf, 0.004F, true);
      const double ud = d.step(static_cast<double>(ef), static_cast<double>(rf),
                               static_cast<double>(0.004F), true);
      worst_u = std::max(worst_u, std::abs(static_cast<double>(uf) - ud) / (1.0 + std::abs(ud)));
      for (int i = 0; i < 4; ++i) {
        const double rd = d.rho()(i);
        worst_rho = std::max(worst_rho,
                             std::abs(static_cast<double>(f.rho()(i)) - rd) / (1.0 + std::abs(rd)));
      }
    }
    std::printf("p0 %g: float vs double worst rho %.3g, worst u %.3g (scaled by 1 + |x|)\n",
                static_cast<double>(p0), worst_rho, worst_u);
    EXPECT_LT(worst_rho, 1e-3);
    EXPECT_LT(worst_u, 1e-3);
  }
}

}  // namespace
