// SPDX-License-Identifier: MIT
#include "sim/failure/failure_fit.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "shared/failure/split_mix64.hpp"
#include "sim/failure/special_functions.hpp"

namespace sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// n log p with 0 log 0 = 0.
double xlogp(double n, double p) {
  return n == 0.0 ? 0.0 : n * std::log(p);
}

/// Bisection for the x in [a, b] where f changes sign (f(a) and f(b) of opposite signs).
template <class F>
double bisect(double a, double b, F f) {
  const bool rising = f(b) > f(a);
  for (int i = 0; i < 200 && b - a > 1e-15; ++i) {
    const double m = 0.5 * (a + b);
    if ((f(m) > 0.0) == rising) {
      b = m;
    } else {
      a = m;
    }
  }
  return 0.5 * (a + b);
}

/// The likelihood-ratio interval of a concave log-likelihood `l` on [lo, hi] around its maximum
/// at `x_hat`: the x with 2 (l(x_hat) - l(x)) <= crit. An end where the data put no bound (the
/// deviance stays below crit up to it) is that end.
template <class L>
FitInterval lr_interval(double x_hat, double lo, double hi, double crit, L l) {
  const double top = l(x_hat);
  const auto excess = [&](double x) { return 2.0 * (top - l(x)) - crit; };
  FitInterval r{lo, hi};
  if (x_hat > lo && excess(lo) > 0.0) r.lo = bisect(lo, x_hat, excess);
  if (x_hat < hi && excess(hi) > 0.0) r.hi = bisect(x_hat, hi, excess);
  return r;
}

}  // namespace

double chi_square_1_quantile(double level) {
  const double z = normal_quantile(0.5 + 0.5 * level);
  return z * z;
}

FreeMatrixFit fit_free_matrix(const TransitionCounts& c, std::span<const std::uint8_t> masks,
                              double prior, double level) {
  if (!(prior > 0.0)) throw std::invalid_argument("the Dirichlet prior must be > 0");
  FreeMatrixFit f;
  const std::size_t k = masks.size();
  const double a_entry = prior / static_cast<double>(k);
  f.masks.assign(masks.begin(), masks.end());
  f.prior = prior;
  f.level = level;
  f.n.assign(k, std::vector<std::uint64_t>(k, 0));
  f.row_total.assign(k, 0);
  f.ml.assign(k, std::vector<double>(k, kNaN));
  f.mean.assign(k, std::vector<double>(k, 0.0));
  f.interval.assign(k, std::vector<FitInterval>(k));
  const double lo_q = 0.5 - 0.5 * level;
  const double hi_q = 0.5 + 0.5 * level;
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) f.n[i][j] = c.n[masks[i]][masks[j]];
    std::uint64_t total = 0;
    for (std::size_t j = 0; j < k; ++j) total += f.n[i][j];
    f.row_total[i] = total;
    const auto ni = static_cast<double>(total);
    if (total > 0) f.parameters += k - 1;
    for (std::size_t j = 0; j < k; ++j) {
      const auto nij = static_cast<double>(f.n[i][j]);
      if (total > 0) {
        f.ml[i][j] = nij / ni;
        f.log_likelihood += xlogp(nij, nij / ni);
      }
      f.mean[i][j] = (nij + a_entry) / (ni + prior);
      const double a = nij + a_entry;
      const double b = ni - nij + static_cast<double>(k - 1) * a_entry;
      FitInterval& iv = f.interval[i][j];
      iv.lo = f.n[i][j] == 0 ? 0.0 : beta_quantile(a, b, lo_q);
      iv.hi = f.n[i][j] == total ? 1.0 : beta_quantile(a, b, hi_q);
    }
  }
  return f;
}

double RuleFamily::probability(std::size_t i, std::size_t j, double lp, double gp) const {
  const RuleRow& r = rows[i];
  if (r.kind == RuleRowKind::Fixed) return r.fixed[j];
  if (j == i) return lp;
  const bool ground_term = r.kind == RuleRowKind::LoopGroundRest;
  if (ground_term && j == 0) return gp;
  for (const std::uint8_t t : r.targets) {
    if (t == j) {
      const double rest = ground_term ? 1.0 - lp - gp : 1.0 - lp;
      return rest / static_cast<double>(r.targets.size());
    }
  }
  return 0.0;
}

int RuleFamily::index_of(std::uint8_t mask) const {
  for (std::size_t i = 0; i < masks.size(); ++i) {
    if (masks[i] == mask) return static_cast<int>(i);
  }
  return -1;
}

RuleFamily derive_rule_family(std::string name, std::uint8_t max_order, const TableBuilder& build) {
  // Three points: A, A with another lp, A with another gp.
  constexpr std::uint32_t kLp = 250'000, kLp2 = 150'000, kGp = 350'000, kGp2 = 150'000;
  fc::FailureTable a, b, g;
  const auto built = [](const fc::FailureTableCheck& c) {
    return c.ok() || c.error == fc::FailureTableError::Unreachable;
  };
  if (!built(build(a, kLp, kGp)) || !built(build(b, kLp2, kGp)) || !built(build(g, kLp, kGp2))) {
    throw std::logic_error("rule family: the table builder refused interior probabilities");
  }
  RuleFamily f;
  f.name = std::move(name);
  f.max_order = max_order;
  const std::size_t k = a.size();
  for (std::size_t i = 0; i < k; ++i) f.masks.push_back(a.mask(i));
  const double one = static_cast<double>(fc::kProbabilityOne);
  const auto w = [&](const fc::FailureTable& t, std::size_t i, std::size_t j) {
    return static_cast<double>(t.weight(i, j));
  };
  for (std::size_t i = 0; i < k; ++i) {
    RuleRow r;
    const bool lp_dep = a.weight(i, i) != b.weight(i, i);
    const bool gp_dep = i != 0 && a.weight(i, 0) != g.weight(i, 0);
    if (!lp_dep) {
      r.kind = RuleRowKind::Fixed;
      for (std::size_t j = 0; j < k; ++j) {
        if (a.weight(i, j) != b.weight(i, j) || a.weight(i, j) != g.weight(i, j))
          throw std::logic_error(
              fmt::format("rule family {}: row {} is of no known kind", f.name, i));
        r.fixed.push_back(w(a, i, j) / one);
      }
    } else {
      r.kind = gp_dep ? RuleRowKind::LoopGroundRest : RuleRowKind::LoopRest;
      for (std::size_t j = 0; j < k; ++j) {
        if (j == i || (gp_dep && j == 0)) continue;
        if (a.weight(i, j) != 0) r.targets.push_back(static_cast<std::uint8_t>(j));
      }
    }
    f.rows.push_back(std::move(r));
    // Check the kind against the built weights (floor and shares: a few units of 2^-32).
    const double lp = kLp / 1e6, gp = kGp / 1e6;
    for (std::size_t j = 0; j < k; ++j) {
      if (std::fabs(f.probability(i, j, lp, gp) * one - w(a, i, j)) > 4.0)
        throw std::logic_error(
            fmt::format("rule family {}: row {} column {} does not follow its kind", f.name, i, j));
    }
  }
  return f;
}

std::vector<RuleFamily> rule_families(const fc::FailureConfig& config) {
  std::vector<RuleFamily> out;
  if (config.table == fc::FailureTableKind::Paper2023) {
    out.push_back(derive_rule_family("paper2023", 0,
                                     [](fc::FailureTable& t, std::uint32_t lp, std::uint32_t gp) {
                                       return t.build_paper2023(lp, gp);
                                     }));
    return out;
  }
  for (std::uint8_t order = 1; order <= config.max_order; ++order) {
    RuleFamily f =
        derive_rule_family(fmt::format("rules, max order {}", order), order,
                           [order](fc::FailureTable& t, std::uint32_t lp, std::uint32_t gp) {
                             return t.build_default(order, lp, gp);
                           });
    if (!out.empty() && out.back().masks == f.masks) break;  // forbidden pairs cap the order
    out.push_back(std::move(f));
  }
  return out;
}

double free_log_likelihood(const TransitionCounts& c, std::span<const std::uint8_t> masks) {
  double ll = 0.0;
  for (const std::uint8_t i : masks) {
    std::uint64_t total = 0;
    for (const std::uint8_t j : masks) total += c.n[i][j];
    for (const std::uint8_t j : masks) {
      const auto n = static_cast<double>(c.n[i][j]);
      ll += xlogp(n, n / static_cast<double>(total));
    }
  }
  return ll;
}

RuleFit fit_rule_family(const TransitionCounts& c, const RuleFamily& f, double level,
                        bool intervals) {
  RuleFit r;
  r.family = f;
  r.covers = true;
  for (std::uint32_t m = 0; m < fc::kMaxFailureStates; ++m) {
    if (((c.observed_masks >> m) & 1U) && f.index_of(static_cast<std::uint8_t>(m)) < 0)
      r.covers = false;
  }
  if (!r.covers) {
    r.log_likelihood = -kInf;
    return r;
  }
  const std::size_t k = f.masks.size();
  // Sufficient statistics; impossible steps (probability 0 at every interior lp, gp) counted.
  const double lp0 = 0.25, gp0 = 0.35;
  for (std::size_t i = 0; i < k; ++i) {
    const RuleRow& row = f.rows[i];
    std::uint64_t ni = 0;
    std::size_t positive = 0;
    for (std::size_t j = 0; j < k; ++j) {
      const std::uint64_t n = c.n[f.masks[i]][f.masks[j]];
      ni += n;
      const bool possible = f.probability(i, j, lp0, gp0) > 0.0;
      positive += possible ? 1U : 0U;
      if (n == 0) continue;
      if (!possible) {
        if (r.impossible == 0) {
          r.impossible_from = f.masks[i];
          r.impossible_to = f.masks[j];
        }
        r.impossible += n;
        continue;
      }
      if (row.kind == RuleRowKind::Fixed) continue;
      if (j == i) {
        r.stays += n;
      } else if (row.kind == RuleRowKind::LoopRest) {
        r.rest_moves += n;
      } else if (j == 0) {
        r.ground_moves += n;
      } else {
        r.other_moves += n;
      }
    }
    if (ni > 0) r.positive_entries_minus_one += positive - 1;
  }
  const auto S = static_cast<double>(r.stays), M = static_cast<double>(r.rest_moves),
             G = static_cast<double>(r.ground_moves), E = static_cast<double>(r.other_moves);
  r.p_loop_identified = S + M + G + E > 0.0;
  r.p_ground_identified = G + E > 0.0;
  r.p_loop = r.p_loop_identified ? S / (S + M + G + E) : 0.0;
  const double q = r.p_ground_identified ? G / (G + E) : 0.0;
  r.p_ground = q * (1.0 - r.p_loop);

  const double crit = intervals ? chi_square_1_quantile(level) : 0.0;
  // lp: its likelihood factor alone (the q factor does not depend on it).
  if (intervals && r.p_loop_identified) {
    r.p_loop_ci = lr_interval(r.p_loop, 0.0, 1.0, crit,
                              [&](double lp) { return xlogp(S, lp) + xlogp(M + G + E, 1.0 - lp); });
  }
  // gp: profile likelihood, lp maximised for each gp.
  const auto l_joint = [&](double lp, double gp) {
    return xlogp(S, lp) + xlogp(M, 1.0 - lp) + xlogp(G, gp) + xlogp(E, 1.0 - lp - gp);
  };
  const auto profile_gp = [&](double gp) {
    double lp = 0.0;
    if (S > 0.0) {
      const double top = 1.0 - gp;
      if (M + E == 0.0) {
        lp = top;
      } else {
        // d/dlp = S / lp - M / (1 - lp) - E / (1 - lp - gp): decreasing, one root in (0, top).
        double a = 0.0, b = top;
        for (int i = 0; i < 100; ++i) {
          const double m = 0.5 * (a + b);
          const double d = S / m - M / (1.0 - m) - (E > 0.0 ? E / (top - m) : 0.0);
          if (d > 0.0) {
            a = m;
          } else {
            b = m;
          }
        }
        lp = 0.5 * (a + b);
      }
    }
    return l_joint(lp, gp);
  };
  if (intervals && r.p_ground_identified) {
    r.p_ground_ci = lr_interval(r.p_ground, 0.0, 1.0, crit, profile_gp);
  }
  r.log_likelihood = r.impossible > 0 ? -kInf : 0.0;
  if (r.impossible == 0) {
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t j = 0; j < k; ++j) {
        const auto n = static_cast<double>(c.n[f.masks[i]][f.masks[j]]);
        r.log_likelihood += xlogp(n, f.probability(i, j, r.p_loop, r.p_ground));
      }
    }
  }
  return r;
}

LikelihoodRatioTest likelihood_ratio_test(const FreeMatrixFit& free, const RuleFit& rule) {
  LikelihoodRatioTest t;
  const double identified =
      (rule.p_loop_identified ? 1.0 : 0.0) + (rule.p_ground_identified ? 1.0 : 0.0);
  t.df = static_cast<double>(rule.positive_entries_minus_one) - identified;
  t.possible = t.df > 0.0;
  if (std::isinf(rule.log_likelihood)) {
    t.statistic = kInf;
    t.p_value = 0.0;
    return t;
  }
  t.statistic = std::max(0.0, 2.0 * (free.log_likelihood - rule.log_likelihood));
  t.p_value = t.possible ? chi_square_survival(t.statistic, t.df) : 1.0;
  return t;
}

void bootstrap_likelihood_ratio_test(LikelihoodRatioTest& t, const TransitionCounts& c,
                                     const RuleFit& rule, std::span<const std::uint8_t> free_masks,
                                     std::size_t replicates, std::uint64_t seed) {
  if (replicates == 0 || std::isinf(rule.log_likelihood) || !t.possible) return;
  const RuleFamily& f = rule.family;
  const std::size_t k = f.masks.size();
  // Cumulative rows at the fitted probabilities.
  std::vector<std::vector<double>> cum(k, std::vector<double>(k, 0.0));
  for (std::size_t i = 0; i < k; ++i) {
    double sum = 0.0;
    for (std::size_t j = 0; j < k; ++j)
      cum[i][j] = sum += f.probability(i, j, rule.p_loop, rule.p_ground);
  }
  fc::SplitMix64 rng(seed);
  std::size_t at_least = 0;
  for (std::size_t b = 0; b < replicates; ++b) {
    TransitionCounts sim{};
    for (const auto& [start, steps] : c.segment_steps) {
      auto state = static_cast<std::size_t>(f.index_of(start));
      sim.observed_masks |= 1U << f.masks[state];
      for (std::uint64_t s = 0; s < steps; ++s) {
        const double u = static_cast<double>(rng.next() >> 11U) * 0x1.0p-53 * cum[state][k - 1];
        std::size_t next = 0;
        while (next + 1 < k && cum[state][next] <= u) ++next;
        ++sim.n[f.masks[state]][f.masks[next]];
        sim.observed_masks |= 1U << f.masks[next];
        state = next;
      }
    }
    const RuleFit refit = fit_rule_family(sim, f, 0.95, false);
    const double stat = 2.0 * (free_log_likelihood(sim, free_masks) - refit.log_likelihood);
    if (stat >= t.statistic - 1e-9 * std::max(1.0, t.statistic)) ++at_least;
  }
  t.replicates = replicates;
  t.bootstrap_p_value = static_cast<double>(1 + at_least) / static_cast<double>(1 + replicates);
}

}  // namespace sim
