// SPDX-License-Identifier: MIT
// Unit behaviour of one RCAC channel; expected values worked by hand from the laws in
// rcac_channel.hpp.
#include "shared/rcac/rcac_channel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace {

using Ch = fc::RcacChannel<double>;
using Cfg = fc::RcacChannelConfig<double>;

Cfg base_config() {
  Cfg c;
  c.p0 = 2.0;
  c.r_e = 1.0;
  c.r_u = 0.5;
  c.u_max = 100.0;
  c.nu_max = 100.0;
  return c;
}

TEST(RcacChannel, OffGivesZeroAndKeepsNothing) {
  Ch ch(base_config());
  EXPECT_EQ(ch.step(1.0, 0.5, 0.01, false), 0.0);
  EXPECT_FALSE(ch.running());
  EXPECT_EQ(ch.log().u, 0.0F);
  EXPECT_FALSE(ch.log().enabled);
}

// Tick 0: gamma_0 = [0, 0, 0, r0]; u_0 = gamma_0 rho_0 = c r0. Only the R_u row is excited:
// S22 = 1/R_u + p r0^2, rho_1(3) = c - (p r0 / S22) r0 c = c / (1 + R_u p r0^2),
// P_1(3,3) = p - p^2 r0^2 / S22 = p / (1 + R_u p r0^2). With p = 2, R_u = 0.5, r0 = 1, c = 0.3:
// u_0 = 0.3, rho_1(3) = 0.15, P_1(3,3) = 1; the other entries stay at P0, rho0.
TEST(RcacChannel, FirstTickShrinksFeedforwardGainByControlWeight) {
  Cfg c = base_config();
  c.rho0 = {0.0, 0.0, 0.0, 0.3};
  Ch ch(c);
  EXPECT_DOUBLE_EQ(ch.step(0.7, 1.0, 0.01, true), 0.3);
  EXPECT_NEAR(ch.rho()(3), 0.15, 1e-15);
  EXPECT_NEAR(ch.covariance()(3, 3), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(ch.covariance()(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(ch.covariance()(0, 3), 0.0);
  EXPECT_DOUBLE_EQ(ch.rho()(0), 0.0);
  EXPECT_NEAR(ch.log().trace_p, 7.0F, 1e-6F);
}

// Proportional term only, R_u = 0, sigma = -1, p = 1, R_e = 1, rho0 = 0.
// Tick 0: e0 = 1, gamma_0 = 0 -> nothing learned. Tick 1: e1 = 0.2, gamma_1 = [e0] = [1],
// u_1 = 0; update row a = sigma gamma_0 = 0 -> nothing learned. Tick 2: e2 = 0.5,
// ehat_2 = e2 + sigma (gamma_1 rho_2 - u_1) = 0.5; a = sigma gamma_1 = -1,
// S11 = 1/R_e + p = 2, K = p a / S11 = -0.5, rho_3 = 0 - K ehat = +0.25,
// P_3 = p - p^2 a^2 / S11 = 0.5. A positive error with e = r - y teaches a positive gain.
TEST(RcacChannel, RetrospectiveUpdateOfProportionalGain) {
  Cfg c = base_config();
  c.p0 = 1.0;
  c.r_u = 0.0;
  c.terms = fc::rcac_term_bit(fc::RcacTerm::Proportional);
  Ch ch(c);
  EXPECT_EQ(ch.step(1.0, 0.0, 0.01, true), 0.0);
  EXPECT_EQ(ch.step(0.2, 0.0, 0.01, true), 0.0);
  EXPECT_EQ(ch.rho()(0), 0.0);
  EXPECT_EQ(ch.step(0.5, 0.0, 0.01, true), 0.0);  // u_2 = gamma_2 rho_2 = 0.2 * 0
  EXPECT_NEAR(ch.rho()(0), 0.25, 1e-15);
  EXPECT_NEAR(ch.covariance()(0, 0), 0.5, 1e-15);
  EXPECT_NEAR(ch.log().zhat, 0.5F, 1e-7F);
  // Tick 3: u_3 = gamma_3 rho_3 = e2 * 0.25 = 0.125.
  EXPECT_NEAR(ch.step(0.0, 0.0, 0.01, true), 0.125, 1e-15);
  // Unselected terms never move.
  EXPECT_EQ(ch.rho()(1), 0.0);
  EXPECT_EQ(ch.covariance()(1, 1), 1.0);
}

TEST(RcacChannel, OutputAndIntegratorAreBounded) {
  Cfg c = base_config();
  c.u_max = 0.2;
  c.nu_max = 0.5;
  c.rho0 = {10.0, 0.0, 0.0, 0.0};
  Ch ch(c);
  for (int k = 0; k < 100; ++k) {
    const double u = ch.step(1.0, 0.0, 0.1, true);
    EXPECT_LE(std::abs(u), 0.2);
  }
  EXPECT_DOUBLE_EQ(ch.integrator(), 0.5);  // 100 * 1.0 * 0.1 = 10 without the bound
  for (int k = 0; k < 100; ++k) (void)ch.step(-1.0, 0.0, 0.1, true);
  EXPECT_DOUBLE_EQ(ch.integrator(), -0.5);
}

TEST(RcacChannel, SwitchingOnMidFlightReinitialises) {
  Cfg c = base_config();
  c.rho0 = {0.1, 0.0, 0.0, 0.0};
  Ch ch(c);
  for (int k = 0; k < 50; ++k) (void)ch.step(std::sin(0.3 * k), std::cos(0.1 * k), 0.01, true);
  ASSERT_NE(ch.rho()(0), 0.1);
  ASSERT_GT(ch.steps(), 0U);
  EXPECT_EQ(ch.step(0.4, 0.1, 0.01, false), 0.0);
  // First tick back on: empty history, so gamma = [0, 0, 0, r] and u = r * rho0(3) = 0.
  EXPECT_EQ(ch.step(0.4, 0.1, 0.01, true), 0.0);
  EXPECT_EQ(ch.steps(), 1U);
  EXPECT_DOUBLE_EQ(ch.rho()(0), 0.1);  // not excited yet: still rho0
  EXPECT_DOUBLE_EQ(ch.covariance()(0, 0), 2.0);
  EXPECT_EQ(ch.resets(), 0U);  // a switch is not a fault
}

class RcacFault : public ::testing::TestWithParam<int> {};

TEST_P(RcacFault, NonFiniteInputResetsOnceAndNeverOutputsNan) {
  const double bad = GetParam() == 0 ? std::numeric_limits<double>::quiet_NaN()
                                     : std::numeric_limits<double>::infinity();
  Cfg c = base_config();
  c.rho0 = {0.2, 0.1, 0.0, 0.1};
  Ch ch(c);
  for (int k = 0; k < 20; ++k) (void)ch.step(0.5 * std::sin(0.7 * k), 0.3, 0.01, true);
  const double u_bad = ch.step(bad, 0.3, 0.01, true);
  EXPECT_EQ(u_bad, 0.0);
  EXPECT_EQ(ch.resets(), 1U);
  EXPECT_EQ(ch.rejected(), 1U);
  EXPECT_DOUBLE_EQ(ch.rho()(0), 0.2);
  EXPECT_DOUBLE_EQ(ch.covariance()(2, 2), 2.0);
  EXPECT_EQ(ch.log().resets, 1U);
  // A bad setpoint, three ticks in a row: one more reset, three more rejections.
  (void)ch.step(0.1, 0.3, 0.01, true);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(ch.step(0.1, bad, 0.01, true), 0.0);
  EXPECT_EQ(ch.resets(), 2U);
  EXPECT_EQ(ch.rejected(), 4U);
  // And a bad dt.
  (void)ch.step(0.1, 0.3, 0.01, true);
  EXPECT_EQ(ch.step(0.1, 0.3, -0.01, true), 0.0);
  EXPECT_EQ(ch.resets(), 3U);
  for (int k = 0; k < 200; ++k) {
    const double u = ch.step(0.5 * std::sin(0.7 * k), 0.3, 0.01, true);
    ASSERT_TRUE(std::isfinite(u));
  }
  EXPECT_EQ(ch.resets(), 3U);
  EXPECT_TRUE(std::isfinite(ch.log().u));
}
INSTANTIATE_TEST_SUITE_P(NanAndInf, RcacFault, ::testing::Values(0, 1));

TEST(RcacChannel, FloatFaultNeverOutputsNan) {
  fc::RcacChannel<float> ch{fc::RcacChannelConfig<float>{}};
  (void)ch.step(0.1F, 0.0F, 0.004F, true);
  const float u = ch.step(std::numeric_limits<float>::quiet_NaN(), 0.0F, 0.004F, true);
  EXPECT_EQ(u, 0.0F);
  EXPECT_EQ(ch.resets(), 1U);
}

// Overflow inside the update (huge but finite data) is caught by the non-finite check of P/rho.
TEST(RcacChannel, OverflowInsideUpdateResets) {
  fc::RcacChannelConfig<float> c;
  c.nu_max = 1e30F;
  c.u_max = 1e30F;
  fc::RcacChannel<float> ch{c};
  (void)ch.step(1e30F, 1e30F, 1.0F, true);
  const float u = ch.step(1e30F, 1e30F, 1.0F, true);
  EXPECT_TRUE(std::isfinite(u));
  EXPECT_GE(ch.resets(), 1U);
}

// The default configuration tests its inputs together with its results, once at the end of the
// update; the other forms test them first. Every form must count the same: each bad input one
// rejection and (after a good tick) one reset, u = 0 and rho back to rho0; dt = 0 and -0 are good.
// r = Inf with the feedforward term masked off reaches the update only as Inf * 0 = NaN.
TEST(RcacChannel, EveryFormCountsBadInputsAlike) {
  using F = fc::RcacChannelConfig<float>;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  F plain;
  plain.rho0 = {0.2F, 0.1F, 0.0F, 0.1F};
  F masked = plain;
  masked.terms = fc::kRcacPiTerms;
  F forgetting = plain;
  forgetting.lambda = 0.99F;
  F one_row = plain;
  one_row.r_u = 0.0F;
  F joseph = plain;
  joseph.covariance = fc::RcacCovarianceForm::Joseph;
  struct Bad {
    float e, r, dt;
  };
  const Bad bad[] = {{nan, 0.3F, 0.004F},  {inf, 0.3F, 0.004F}, {-inf, 0.3F, 0.004F},
                     {0.1F, nan, 0.004F},  {0.1F, inf, 0.004F}, {0.1F, -inf, 0.004F},
                     {0.1F, 0.3F, nan},    {0.1F, 0.3F, inf},   {0.1F, 0.3F, -0.004F},
                     {0.1F, 0.3F, -1e-30F}};
  for (const F& c : {plain, masked, forgetting, one_row, joseph}) {
    fc::RcacChannel<float> ch{c};
    for (int k = 0; k < 20; ++k) {
      (void)ch.step(0.5F * std::sin(0.7F * static_cast<float>(k)), 0.3F, 0.004F, true);
    }
    std::uint32_t n = 0;
    for (const Bad& b : bad) {
      (void)ch.step(0.2F, 0.3F, 0.004F, true);
      ASSERT_GT(ch.steps(), 0U);
      EXPECT_EQ(ch.step(b.e, b.r, b.dt, true), 0.0F) << "input " << n;
      ++n;
      EXPECT_EQ(ch.rejected(), n);
      EXPECT_EQ(ch.resets(), n);
      EXPECT_EQ(ch.steps(), 0U);
      EXPECT_EQ(ch.rho()(0), 0.2F);
      EXPECT_EQ(ch.covariance()(1, 1), c.p0);
    }
    // A zero dt (either sign) is a good tick: no reset, one more step.
    for (const float dt : {0.0F, -0.0F, 0.004F}) {
      const std::uint32_t steps = ch.steps();
      EXPECT_TRUE(std::isfinite(ch.step(0.1F, 0.3F, dt, true)));
      EXPECT_EQ(ch.steps(), steps + 1U);
    }
    EXPECT_EQ(ch.resets(), n);
    EXPECT_EQ(ch.rejected(), n);
  }
}

// A fault inside the update on finite inputs resets but is not a rejected input, whichever test
// of the update catches it.
TEST(RcacChannel, FaultInsideUpdateIsNotARejectedInput) {
  for (const auto form : {fc::RcacCovarianceForm::Symmetric, fc::RcacCovarianceForm::Joseph}) {
    fc::RcacChannelConfig<float> c;
    c.nu_max = 1e30F;
    c.u_max = 1e30F;
    c.covariance = form;
    fc::RcacChannel<float> ch{c};
    (void)ch.step(1e30F, 1e30F, 1.0F, true);
    EXPECT_EQ(ch.step(1e30F, 1e30F, 1.0F, true), 0.0F);
    EXPECT_EQ(ch.resets(), 1U);
    EXPECT_EQ(ch.rejected(), 0U);
    EXPECT_EQ(ch.steps(), 0U);
  }
}

// The output limit and the integrator bound (fmin / fmax on target) against std::clamp.
TEST(RcacChannel, ClampEqualsStdClampForFiniteValues) {
  const float m = std::numeric_limits<float>::max();
  for (const float lim : {1.0F, 0.25F, 1e30F}) {
    for (const float x : {0.0F, -0.0F, 0.5F, -0.5F, 1.0F, -1.0F, 0.25F, -0.25F, 2.0F, -2.0F, 1e30F,
                          -1e30F, m, -m, std::numeric_limits<float>::denorm_min()}) {
      const float got = fc::rcac_clamp(x, lim);
      const float want = std::clamp(x, -lim, lim);
      EXPECT_EQ(got, want) << x << " within " << lim;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << x << " within " << lim;
    }
    EXPECT_EQ(fc::rcac_clamp(std::numeric_limits<float>::infinity(), lim), lim);
    EXPECT_EQ(fc::rcac_clamp(-std::numeric_limits<float>::infinity(), lim), -lim);
  }
}

TEST(RcacChannel, ConfigureValidatesAndKeepsOldOnError) {
  Ch ch(base_config());
  Cfg c = base_config();
  c.lambda = 1.5;
  EXPECT_EQ(ch.configure(c), fc::RcacConfigError::Lambda);
  c = base_config();
  c.sigma = 0;
  EXPECT_EQ(ch.configure(c), fc::RcacConfigError::Sigma);
  c = base_config();
  c.terms = 0x10;
  EXPECT_EQ(ch.configure(c), fc::RcacConfigError::Terms);
  c = base_config();
  c.p0 = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ch.configure(c), fc::RcacConfigError::P0);
  c = base_config();
  c.r_u = -1.0;
  EXPECT_EQ(ch.configure(c), fc::RcacConfigError::Ru);
  EXPECT_DOUBLE_EQ(ch.config().p0, 2.0);
  EXPECT_STREQ(fc::to_string(fc::RcacConfigError::Sigma), "sigma must be -1 or +1");
}

// The default form carries P gamma_{k-1} over from the previous tick's control row; a change of
// R_u (here from 0, where nothing is carried, to > 0) or of the form between ticks must recompute
// it. Reference: the Joseph form, which forms P gamma_{k-1} from P every tick and equals the
// default form in exact arithmetic; fed the same data both stay within double rounding.
TEST(RcacChannel, CarriedCovarianceProductSurvivesReconfiguration) {
  Cfg c = base_config();
  c.r_u = 0.0;
  c.rho0 = {0.1, 0.0, 0.05, 0.2};
  Cfg joseph = c;
  joseph.covariance = fc::RcacCovarianceForm::Joseph;
  Ch fast(c);
  Ch ref(joseph);
  const auto feed = [&](int from, int to) {
    for (int k = from; k < to; ++k) {
      const double e = std::sin(0.37 * k) + 0.2 * std::cos(1.3 * k);
      const double r = 0.5 * std::sin(0.11 * k);
      const double uf = fast.step(e, r, 0.02, true);
      const double ur = ref.step(e, r, 0.02, true);
      ASSERT_NEAR(uf, ur, 1e-9 * (1.0 + std::fabs(ur))) << "tick " << k;
    }
  };
  feed(0, 40);  // one row: nothing carried
  c.r_u = 0.3;
  joseph.r_u = 0.3;
  ASSERT_EQ(fast.configure(c), fc::RcacConfigError::None);
  ASSERT_EQ(ref.configure(joseph), fc::RcacConfigError::None);
  feed(40, 120);  // two rows: the first tick needs P gamma_{k-1} of the one-row P
  c.covariance = fc::RcacCovarianceForm::Joseph;
  ASSERT_EQ(fast.configure(c), fc::RcacConfigError::None);
  feed(120, 140);
  c.covariance = fc::RcacCovarianceForm::Symmetric;
  ASSERT_EQ(fast.configure(c), fc::RcacConfigError::None);
  feed(140, 200);  // back from the Joseph form: recomputed again
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(fast.rho()(i), ref.rho()(i), 1e-9);
  EXPECT_EQ(fast.resets(), 0U);
}

// Effective where eigen_assert is live (the Debug / host-asan build): an Eigen heap allocation
// inside step() would abort there.
TEST(RcacChannel, StepDoesNotAllocate) {
  fc::RcacChannel<float> ch{fc::RcacChannelConfig<float>{}};
  fc::RcacChannelConfig<float> j;
  j.covariance = fc::RcacCovarianceForm::Joseph;
  fc::RcacChannel<float> cj{j};
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 100; ++k) {
    (void)ch.step(0.01F * static_cast<float>(k % 7), 0.1F, 0.004F, true);
    (void)cj.step(0.01F * static_cast<float>(k % 7), 0.1F, 0.004F, true);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  SUCCEED();
}

}  // namespace
