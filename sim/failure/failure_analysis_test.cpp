// SPDX-License-Identifier: MIT
#include "sim/failure/failure_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "shared/failure/failure_chain.hpp"
#include "sim/failure/failure_input_error.hpp"

namespace {

fc::FailureTable default_table() {
  fc::FailureTable t;
  EXPECT_TRUE(t.build_default(3, 300'000, 400'000).ok());
  return t;
}

// Weights are 2^-32 floors of the ideal probabilities, so exact answers differ by ~1e-9.
constexpr double kTol = 1e-8;

TEST(FailureAnalysis, TwoStateChainByHand) {
  // p(0->1) = 1/4, p(1->0) = 1/2: pi = (2/3, 1/3); dwell 1/(1 - 3/4) = 4 s and 1/(1 - 1/2) = 2 s.
  const std::vector<std::uint8_t> masks{0, fc::bit_of(fc::Actuator::AilL)};
  fc::FailureWeights w{};
  w[0][0] = 3 * (fc::kProbabilityOne / 4);
  w[0][1] = fc::kProbabilityOne / 4;
  w[1][0] = fc::kProbabilityOne / 2;
  w[1][1] = fc::kProbabilityOne / 2;
  fc::FailureTable t;
  ASSERT_TRUE(t.build(masks, w).ok());
  const sim::ChainAnalysis a = sim::analyse_chain(t, 1'000'000);
  EXPECT_NEAR(a.stationary[0], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.stationary[1], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(a.dwell_s[0], 4.0, 1e-12);
  EXPECT_NEAR(a.dwell_s[1], 2.0, 1e-12);
  EXPECT_NEAR(a.failed_fraction[0], 1.0 / 3.0, 1e-12);
  EXPECT_EQ(a.failed_fraction[1], 0.0);
}

TEST(FailureAnalysis, OrderOneChainByHand) {
  // Singles go back to ground with 0.7: pi_g = 0.3 pi_g + 0.7 (1 - pi_g) -> pi_g = 1/2, and the
  // five singles share the other half. Dwell on ground at 4 Hz: 0.25 s / 0.7.
  fc::FailureTable t;
  ASSERT_TRUE(t.build_default(1, 300'000, 400'000).ok());
  const sim::ChainAnalysis a = sim::analyse_chain(t, 250'000);
  EXPECT_NEAR(a.stationary[0], 0.5, kTol);
  for (std::size_t s = 1; s < 6; ++s) EXPECT_NEAR(a.stationary[s], 0.1, kTol);
  EXPECT_NEAR(a.dwell_s[0], 0.25 / 0.7, kTol);
  for (double f : a.failed_fraction) EXPECT_NEAR(f, 0.1, kTol);
}

TEST(FailureAnalysis, DefaultChainMatchesTheClassBalanceEquationsSolvedByHand) {
  // By symmetry (AIL_L<->AIL_R, ELE<->THR, and {AIL}<->{ELE,THR}) the states fall in classes:
  // g ground; a each of the 4 non-rudder singles; r RUD; d each of the 4 aileron+ELE/THR doubles;
  // e each of the 4 X+RUD doubles; t each of the 4 triples. Neighbour counts: a 3, r 4, d 3, e 4,
  // t 3, so with rest 0.3:
  //   g = 0.3 g + 0.4 (1 - g)                 -> g = 4/11
  //   a = 0.14 g + 0.3 a + 2 (0.1 d) + 0.075 e
  //   r = 0.14 g + 0.3 r + 4 (0.075 e)
  //   d = 0.3 d + 2 (0.1 a) + 0.1 t
  //   e = 0.3 e + 0.1 a + 0.075 r + 2 (0.1 t)
  //   t = 0.3 t + 0.1 d + 2 (0.075 e)
  // solved with exact fractions: a = 1701/20680, r = 427/5170, d = 511/20680, e = 119/5170,
  // t = 35/4136 (and g + 4a + r + 4d + 4e + 4t = 1).
  const fc::FailureTable t = default_table();
  const sim::ChainAnalysis an = sim::analyse_chain(t, 1'000'000);
  const double g = 4.0 / 11.0, a = 1701.0 / 20680.0, r = 427.0 / 5170.0, d = 511.0 / 20680.0,
               e = 119.0 / 5170.0, tr = 35.0 / 4136.0;
  const std::vector<double> expected{g,  a,  a,  a, a, r,  // ground, singles
                                     d,  d,  d,  d, e, e,
                                     e,  e,  // AIL+ELE/THR doubles, X+RUD doubles
                                     tr, tr, tr, tr};
  ASSERT_EQ(an.stationary.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(an.stationary[i], expected[i], kTol) << sim::mask_name(t.mask(i));
  }
  // Failed fractions: AIL_L is failed in its single, 2 d-doubles, 1 e-double and 2 triples.
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(an.failed_fraction[k], a + 2 * d + e + 2 * tr, kTol);
  EXPECT_NEAR(an.failed_fraction[4], r + 4 * e + 4 * tr, kTol);
  for (double dw : an.dwell_s) EXPECT_NEAR(dw, 1.0 / 0.7, kTol);
  EXPECT_EQ(an.reachable, (1U << 18) - 1U);
}

TEST(FailureAnalysis, NonUniqueStationaryDistributionIsReported) {
  // Ground and AIL_L both absorbing: two closed classes.
  const std::vector<std::uint8_t> masks{0, 1};
  fc::FailureWeights w{};
  w[0][0] = fc::kProbabilityOne;
  w[1][1] = fc::kProbabilityOne;
  fc::FailureTable t;
  ASSERT_EQ(t.build(masks, w, true).error, fc::FailureTableError::Unreachable);
  EXPECT_THROW((void)sim::analyse_chain(t, 1'000'000), sim::FailureInputError);
}

TEST(FailureAnalysis, MaskNames) {
  EXPECT_EQ(sim::mask_name(0), "ground");
  EXPECT_EQ(sim::mask_name(1 | 16), "AIL_L+RUD");
}

// Statistical check of the sampler against the matrix and the solved stationary distribution:
// 10^7 bare steps of the chain (no timing), every row's transition counts within 4 sigma of
// binomial(n_i, p_ij) and every state's occupancy within 4 sigma of n pi_j, with the Markov-chain
// variance pi_j (2 z_jj - 1 - pi_j) from the fundamental matrix Z = (I - P + 1 pi^T)^-1
// (Kemeny & Snell, Finite Markov Chains, 4.6).
TEST(FailureAnalysis, TenMillionStepsMatchMatrixAndStationaryWithinFourSigma) {
  const fc::FailureTable t = default_table();
  const std::size_t n = t.size();
  const sim::DenseMatrix p = sim::transition_matrix(t);
  const std::vector<double> pi = sim::stationary_distribution(p);

  fc::FailureChain chain(t);
  chain.configure(20231213, 1'000'000);
  chain.restart();
  constexpr std::uint64_t kSteps = 10'000'000;
  std::vector<std::uint64_t> visits(n, 0);
  std::vector<std::uint64_t> counts(n * n, 0);
  std::uint8_t s = chain.state();
  for (std::uint64_t k = 0; k < kSteps; ++k) {
    const std::uint8_t next = chain.step();
    ++visits[s];
    ++counts[s * n + next];
    s = next;
  }

  for (std::size_t i = 0; i < n; ++i) {
    const double ni = static_cast<double>(visits[i]);
    ASSERT_GT(ni, 0.0);
    for (std::size_t j = 0; j < n; ++j) {
      const double c = static_cast<double>(counts[i * n + j]);
      const double pij = p(i, j);
      if (pij == 0.0) {
        EXPECT_EQ(c, 0.0) << "edge " << i << "->" << j << " is not in the matrix";
        continue;
      }
      const double sigma = std::sqrt(ni * pij * (1.0 - pij));
      EXPECT_LE(std::fabs(c - ni * pij), 4.0 * sigma) << "row " << i << " -> " << j;
    }
  }

  sim::DenseMatrix m(n);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) m(r, c) = (r == c ? 1.0 : 0.0) - p(r, c) + pi[c];
  }
  const auto z = sim::invert(m);
  ASSERT_TRUE(z.has_value());
  for (std::size_t j = 0; j < n; ++j) {
    const double var = pi[j] * (2.0 * (*z)(j, j) - 1.0 - pi[j]);
    ASSERT_GT(var, 0.0);
    const double sigma = std::sqrt(static_cast<double>(kSteps) * var);
    EXPECT_LE(std::fabs(static_cast<double>(visits[j]) - static_cast<double>(kSteps) * pi[j]),
              4.0 * sigma)
        << "occupancy of state " << j;
  }
}

}  // namespace

namespace {

TEST(FailureAnalysis, Paper2023StationaryDistributionIsTheModulesOwn) {
  // Published for the module's table with lp 0.3, gp 0.4: NO_FAIL 0.403; LAIL, RAIL, ELE, THR
  // 0.101 each; INVALID_1 0.035; ROLL_PITCH 0.050; MASSIVE_1 0.031; per-index failed time AIL_L
  // 0.258, AIL_R 0.136, ELE 0.219, THR 0.157, RUD 0.065 (three decimals).
  fc::FailureTable t;
  (void)t.build_paper2023(300'000, 400'000);
  const sim::ChainAnalysis a = sim::analyse_chain(t, 1'000'000);
  EXPECT_NEAR(a.stationary[0], 0.403, 5e-4);
  for (std::size_t i = 1; i <= 4; ++i) EXPECT_NEAR(a.stationary[i], 0.101, 5e-4);
  EXPECT_NEAR(a.stationary[6], 0.035, 5e-4);
  EXPECT_NEAR(a.stationary[7], 0.050, 5e-4);
  EXPECT_NEAR(a.stationary[13], 0.031, 5e-4);
  for (const std::size_t i : {5, 9, 12}) EXPECT_EQ(a.stationary[i], 0.0) << "unreachable " << i;
  const std::array<double, 5> frac{0.258, 0.136, 0.219, 0.157, 0.065};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(a.failed_fraction[k], frac[k], 5e-4) << k;
}

}  // namespace

namespace {

// The joint chain's sampler in the suite, bounded: 10^6 bare steps (about 0.1 s); the 10^7-step
// run is `fwsim failure --sensor-profile joint --simulate 10000000` (sim/failure/README.md).
TEST(JointChainAnalysis, AMillionStepsMatchTheMatrixWithinFiveSigma) {
  auto t = std::make_unique<fc::JointFailureTable>();
  ASSERT_TRUE(t->build(fc::JointRules{}).ok());
  const sim::SamplerCheck c = sim::check_joint_sampler(*t, 20231213, 1'000'000);
  EXPECT_EQ(c.off_edges, 0U);
  EXPECT_GT(c.edges, 1000U);
  EXPECT_LE(c.worst_edge_sigma, 5.0);
  EXPECT_LE(c.worst_occupancy_sigma, 5.0);
  EXPECT_GT(c.worst_edge_sigma, 1.0) << "a check that never deviates measures nothing";
}

TEST(JointChainAnalysis, ComponentFractionsAndFailureLengthsFollowTheStationaryChain) {
  auto t = std::make_unique<fc::JointFailureTable>();
  ASSERT_TRUE(t->build(fc::JointRules{}).ok());
  const sim::JointChainAnalysis a = sim::analyse_joint_chain(*t, 2'000'000);
  double sum = 0.0;
  for (double p : a.stationary) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // Equal class weights: every actuator of a forbidden pair alike, GPS = airspeed = baro, and the
  // three attitude-critical sensors alike (each excludes the other two), up to the remainder units
  // (one in 2^32) that go to the first targets of a row.
  EXPECT_NEAR(a.failed_fraction[0], a.failed_fraction[1], 1e-8);
  EXPECT_NEAR(a.failed_fraction[5], a.failed_fraction[6], 1e-8);
  EXPECT_NEAR(a.failed_fraction[8], a.failed_fraction[10], 1e-8);
  EXPECT_LT(a.failed_fraction[8], a.failed_fraction[5]) << "attitude sensors are more limited";
  // A lone failure from ground: stays with p_loop, so a failure lasts at least one step; every
  // mean failure length is at least one period (2 s) and finite.
  for (std::size_t c = 0; c < fc::kComponentCount; ++c) {
    EXPECT_GE(a.failure_dwell_s[c], 2.0) << c;
    EXPECT_TRUE(std::isfinite(a.failure_dwell_s[c]));
  }
  // Little's law against the sampler's empirical failure lengths for GPS.
  fc::JointFailureChain chain(*t);
  chain.configure(5, 2'000'000);
  chain.restart();
  std::uint64_t failed = 0;
  std::uint64_t onsets = 0;
  bool before = false;
  constexpr std::uint64_t kSteps = 400'000;
  for (std::uint64_t k = 0; k < kSteps; ++k) {
    const bool now = (t->mask(chain.step()) & fc::bit_of_sensor(fc::Sensor::Gps)) != 0U;
    failed += now ? 1U : 0U;
    onsets += (now && !before) ? 1U : 0U;
    before = now;
  }
  EXPECT_NEAR(double(failed) / double(kSteps), a.failed_fraction[5], 0.003);
  EXPECT_NEAR(2.0 * double(failed) / double(onsets), a.failure_dwell_s[5], 0.05);
  EXPECT_EQ(sim::component_mask_name(fc::bit_of_sensor(fc::Sensor::Gps) | 1U), "AIL_L+GPS");
}

}  // namespace
