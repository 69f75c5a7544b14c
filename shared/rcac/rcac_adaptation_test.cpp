// SPDX-License-Identifier: MIT
// RCAC added to a PI loop on SISO discrete plants (float channel, as on target).
//   plant   y_{k+1} = a1 y_k + a2 y_{k-1} + b v_k,   v_k = alpha * PI_k + u_k,
//   PI_k = kp e_k + ki sum e dt,  e_k = r_k - (y_k + noise),  r = +-1 square wave, 20 s period.
// b > 0 and e = r - y make the u -> e Markov parameter negative: sigma = -1, as in flight.
// RCAC uses the paper's angle-loop defaults (P0 = 1, R_u = 0.001), all four terms, rho0 = 0.
// The poorly tuned PI (kp = 0.2, ki = 0.1) is 100x too soft; the well-tuned gains minimise the
// PI's own IAE on a grid (kp, ki in 1.25x steps), so there is little left to win.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "shared/rcac/rcac_channel.hpp"

namespace {

struct Plant {
  double a1, a2, b;
};

constexpr Plant kFirstOrder{0.98, 0.0, 0.02};     // tau = 1 s at dt = 0.02 s, DC gain 1
constexpr Plant kSecondOrder{1.8, -0.85, 0.05};   // poles 0.9 +- 0.2i, lightly damped, DC gain 1
constexpr Plant kWeakActuator{0.98, 0.0, 0.002};  // sign-correct, gain 10x too small
constexpr double kDt = 0.02;
constexpr int kSteps = 20000;  // 400 s

double reference(int k) {
  return ((k / 500) % 2 == 0) ? 1.0 : -1.0;
}

/// Integral of |e| dt over the run.
double tracking_error_integral(const Plant& p, double kp, double ki, bool rcac, float alpha) {
  fc::RcacChannelConfig<float> c;
  c.p0 = 1.0F;
  c.r_u = 0.001F;
  c.u_max = 10.0F;
  c.nu_max = 10.0F;
  fc::RcacChannel<float> ch(c);
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, 0.005);
  double y = 0.0, y1 = 0.0, integ = 0.0, iae = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const double r = reference(k);
    const double e_true = r - y;
    const double e = e_true - noise(rng);
    integ += e * kDt;
    const double pid = kp * e + ki * integ;
    const float u =
        ch.step(static_cast<float>(e), static_cast<float>(r), static_cast<float>(kDt), rcac);
    const double v =
        rcac ? static_cast<double>(fc::rcac_mix(alpha, static_cast<float>(pid), u)) : pid;
    const double yn = p.a1 * y + p.a2 * y1 + p.b * v;
    y1 = y;
    y = yn;
    iae += std::abs(e_true) * kDt;
    if (!std::isfinite(y)) return std::numeric_limits<double>::infinity();
  }
  EXPECT_EQ(ch.resets(), 0U);
  return iae;
}

struct Case {
  const char* name;
  Plant plant;
  double kp_good, ki_good;
  double poor_factor;  ///< asserted: IAE(PI + RCAC) <= factor * IAE(poor PI)
};

class RcacAdaptation : public ::testing::TestWithParam<Case> {};

TEST_P(RcacAdaptation, ImprovesPoorPiAndDoesNotSpoilGoodPi) {
  const Case& c = GetParam();
  const double poor = tracking_error_integral(c.plant, 0.2, 0.1, false, 1.0F);
  const double poor_rcac = tracking_error_integral(c.plant, 0.2, 0.1, true, 1.0F);
  const double poor_rcac_half = tracking_error_integral(c.plant, 0.2, 0.1, true, 0.5F);
  const double good = tracking_error_integral(c.plant, c.kp_good, c.ki_good, false, 1.0F);
  const double good_rcac = tracking_error_integral(c.plant, c.kp_good, c.ki_good, true, 1.0F);
  std::printf(
      "%s: IAE poor PI %.2f, +RCAC a=1 %.2f (x%.3f), a=0.5 %.2f (x%.3f); "
      "good PI %.2f, +RCAC %.2f (x%.3f)\n",
      c.name, poor, poor_rcac, poor_rcac / poor, poor_rcac_half, poor_rcac_half / poor, good,
      good_rcac, good_rcac / good);
  EXPECT_LT(poor_rcac, c.poor_factor * poor);
  EXPECT_LT(poor_rcac_half, c.poor_factor * poor);
  EXPECT_LT(good_rcac, 1.15 * good);  // "not materially worse": at most 15 % more
}

INSTANTIATE_TEST_SUITE_P(Plants, RcacAdaptation,
                         ::testing::Values(Case{"first_order", kFirstOrder, 34.7, 33.1, 0.25},
                                           Case{"second_order", kSecondOrder, 1.9, 6.9, 0.25},
                                           Case{"weak_actuator", kWeakActuator, 347.0, 331.0, 0.5}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                           return std::string(p.param.name);
                         });

}  // namespace
