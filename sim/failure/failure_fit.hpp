// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_table.hpp"
#include "sim/failure/failure_observations.hpp"

namespace sim {

/// A two-sided interval [lo, hi].
struct FitInterval {
  double lo = 0.0;
  double hi = 1.0;
};

/// The free transition matrix over a state set: maximum likelihood n_ij / n_i, and the posterior
/// of each row under a symmetric Dirichlet prior of total strength `prior` per row (a = prior / K
/// per entry; 1 is Perks' prior, worth one step per row): entry (i, j) is
/// Beta(n_ij + a, n_i - n_ij + (K - 1) a); its interval is the equal-tailed credible interval,
/// with the lower end 0 when n_ij = 0 and the upper end 1 when n_ij = n_i (so that a transition
/// never seen, or always seen, keeps the bound the data cannot move).
struct FreeMatrixFit {
  std::vector<std::uint8_t> masks;            ///< the states, in table order
  std::vector<std::vector<std::uint64_t>> n;  ///< counts [from][to]
  std::vector<std::uint64_t> row_total;       ///< n_i
  std::vector<std::vector<double>> ml;        ///< n_ij / n_i (NaN for a row never left)
  std::vector<std::vector<double>> mean;      ///< posterior mean (n_ij + a) / (n_i + prior)
  std::vector<std::vector<FitInterval>> interval;
  double prior = 1.0;  ///< per row
  double level = 0.95;
  double log_likelihood = 0.0;  ///< at the ML
  std::size_t parameters = 0;   ///< (K - 1) per row with n_i > 0
};

FreeMatrixFit fit_free_matrix(const TransitionCounts& c, std::span<const std::uint8_t> masks,
                              double prior, double level = 0.95);

/// How a row of a rule table depends on p_loop (lp) and p_ground (gp).
enum class RuleRowKind : std::uint8_t {
  LoopRest,        ///< stay lp; the rest, 1 - lp, split equally over `targets`
  LoopGroundRest,  ///< stay lp, ground gp; the rest, 1 - lp - gp, split equally over `targets`
  Fixed,           ///< probabilities that do not depend on lp, gp (`fixed`)
};

struct RuleRow {
  RuleRowKind kind = RuleRowKind::LoopRest;
  std::vector<std::uint8_t> targets;  ///< state indices
  std::vector<double> fixed;          ///< Fixed rows: the row's probabilities
};

/// A family of tables parameterised by (lp, gp) over a fixed state set: the rules for one max
/// order, or the 2023 module's table. Derived from the project's own table builder (built at three
/// parameter points, each row's dependence read off and checked against the kinds above), so the
/// fitted family is exactly the one the flight code builds.
struct RuleFamily {
  std::string name;            ///< "rules, max order 2" or "paper2023"
  std::uint8_t max_order = 0;  ///< 0 for the 2023 table
  std::vector<std::uint8_t> masks;
  std::vector<RuleRow> rows;
  /// Probability of i -> j at (lp, gp), the exact real-valued rule (before integer weights).
  double probability(std::size_t i, std::size_t j, double lp, double gp) const;
  /// Index of a mask, or -1.
  int index_of(std::uint8_t mask) const;
};

using TableBuilder = std::function<fc::FailureTableCheck(fc::FailureTable&, std::uint32_t lp_ppm,
                                                         std::uint32_t gp_ppm)>;
RuleFamily derive_rule_family(std::string name, std::uint8_t max_order, const TableBuilder& build);

/// The families the configuration's table kind spans: the rules for max order 1 .. the
/// configured one (orders with the same state set once), or the 2023 table alone.
std::vector<RuleFamily> rule_families(const fc::FailureConfig& config);

/// The rule family's fit: lp and gp by maximum likelihood (closed form: with q = gp / (1 - lp)
/// the likelihood factors into lp^S (1 - lp)^(M + G + E) q^G (1 - q)^E), each with its profile
/// likelihood-ratio interval.
struct RuleFit {
  RuleFamily family;
  bool covers = false;             ///< every observed state is in the family's state set
  std::uint64_t stays = 0;         ///< S: self-loops of the rows that depend on lp
  std::uint64_t rest_moves = 0;    ///< M: other steps of the LoopRest rows
  std::uint64_t ground_moves = 0;  ///< G: steps to ground of the LoopGroundRest rows
  std::uint64_t other_moves = 0;   ///< E: other steps of the LoopGroundRest rows
  double p_loop = 0.0;
  double p_ground = 0.0;
  FitInterval p_loop_ci;
  FitInterval p_ground_ci;
  bool p_loop_identified = false;
  bool p_ground_identified = false;
  double log_likelihood = 0.0;   ///< -inf when a step has probability 0 under the family
  std::uint64_t impossible = 0;  ///< steps the family cannot make
  std::uint8_t impossible_from = 0, impossible_to = 0;  ///< the first such (masks)
  std::size_t positive_entries_minus_one = 0;  ///< sum over observed rows of (entries > 0) - 1
};

/// `intervals` false skips the intervals (the bootstrap refits thousands of times).
RuleFit fit_rule_family(const TransitionCounts& c, const RuleFamily& f, double level = 0.95,
                        bool intervals = true);

/// The free matrix's log-likelihood at its ML over `masks`: sum n_ij log(n_ij / n_i).
double free_log_likelihood(const TransitionCounts& c, std::span<const std::uint8_t> masks);

/// Likelihood-ratio test of the rule family (null) against the free matrix: statistic
/// 2 (l_free - l_rule), chi-square with sum over observed rows of (d_i - 1) minus the rule's
/// identified parameters degrees of freedom, where d_i counts the entries the rules give a
/// positive probability (entries the rules forbid are not free under the null).
///
/// With few steps per row the chi-square approximation is too liberal (on 1680 steps of the
/// experiment's own logs it gave p = 0.024 for the very rules flown), so the test also has a
/// parametric bootstrap p-value: `replicates` data sets of the same segments (start states and
/// step counts) simulated from the fitted rules, each refitted, p = (1 + #{T* >= T}) / (1 + B).
struct LikelihoodRatioTest {
  double statistic = 0.0;
  double df = 0.0;
  double p_value = 1.0;        ///< chi-square
  bool possible = false;       ///< df > 0
  std::size_t replicates = 0;  ///< bootstrap data sets (0: not run)
  double bootstrap_p_value = 1.0;
  /// The p-value the verdict uses: the bootstrap's when it ran.
  double p() const { return replicates > 0 ? bootstrap_p_value : p_value; }
};
LikelihoodRatioTest likelihood_ratio_test(const FreeMatrixFit& free, const RuleFit& rule);

/// Adds the parametric bootstrap to `t` (same seed, same answer). Skipped for a rule fit of
/// likelihood 0 (nothing to simulate: the test already rejects).
void bootstrap_likelihood_ratio_test(LikelihoodRatioTest& t, const TransitionCounts& c,
                                     const RuleFit& rule, std::span<const std::uint8_t> free_masks,
                                     std::size_t replicates, std::uint64_t seed = 20'231);

/// chi-square(1) quantile at `level`: the profile likelihood interval's threshold.
double chi_square_1_quantile(double level);

}  // namespace sim
