// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "shared/rcac/rcac_channel_config.hpp"
#include "shared/rcac/rcac_log_record.hpp"
#include "shared/rcac/rcac_mix.hpp"
#include "shared/rcac/rcac_term.hpp"

// The per-tick loops have at most 10 iterations; fully unrolled, every local array is a set of
// FPU registers (a partly unrolled loop would keep the array in memory).
#if defined(__GNUC__)
#define FC_RCAC_UNROLL _Pragma("GCC unroll 16")
#define FC_RCAC_INLINE [[gnu::always_inline]] inline
#define FC_RCAC_NOINLINE [[gnu::noinline]]
#else
#define FC_RCAC_UNROLL
#define FC_RCAC_INLINE inline
#define FC_RCAC_NOINLINE
#endif

namespace fc {

/// Retrospective Cost Adaptive Control for one SISO loop (shared/rcac/README.md; paper section
/// "Adaptive Control Law", its two typos resolved). Fixed-size Eigen, no heap, no exceptions.
///
/// Tick k (k = 0 after each (re)initialisation) receives e_k (setpoint - measured), r_k (setpoint)
/// and dt, and returns u_k, which the caller mixes as out = alpha * PID + u_k (rcac_mix()).
///
///   regressor  gamma_k = [e_{k-1}, nu_{k-1}, e_{k-1} - e_{k-2}, r_k] .* mask     (1x4)
///              nu_k = clamp(nu_{k-1} + e_k dt, +-nu_max)           (integrator of e, bounded)
///              e_{-1} = e_{-2} = nu_{-1} = 0, gamma_{-1} = 0, u_{-1} = 0
///   control    u_k = clamp(gamma_k rho_k, +-u_max)                 (paper: u_k = gamma_k rho_k)
///   retrospective error (filter sigma q^-1, sigma = sign of the u -> e Markov parameter):
///              ehat_n(rho) = e_n + sigma (gamma_{n-1} rho - u_{n-1})
///   cost       J_k(rho) = sum_{n=0..k} lambda^{k-n} [R_e ehat_n(rho)^2 + R_u (gamma_n rho)^2]
///                       + lambda^{k+1} (rho - rho0)^T P0^-1 (rho - rho0)
///   update     rho_{k+1} = argmin J_k, by block RLS on Gamma_k = [sigma gamma_{k-1}; gamma_k]
///              (2x4) with R = diag(R_e, R_u):
///                S = lambda R^-1 + Gamma_k P_k Gamma_k^T             (2x2, closed-form inverse)
///                K = P_k Gamma_k^T S^-1                                  (4x2)
///                rho_{k+1} = rho_k - K [ehat_k(rho_k); gamma_k rho_k]
///                P_{k+1} = (P_k - K Gamma_k P_k) / lambda                (symmetric form), or
///                P_{k+1} = [(I - K Gamma) P_k (I - K Gamma)^T + K lambda R^-1 K^T] / lambda
///              with P_0 = P0 = p0 I. Expanding rho_{k+1} gives the paper's recursion
///                rho_{k+1} = rho_k - sigma P_{k+1} gamma_{k-1}^T R_e ehat_k(rho_k)
///                                  - P_{k+1} gamma_k^T R_u gamma_k rho_k,
///              i.e. with lambda = 1 the normal equations
///                [P0^-1 + sum_n (R_e gamma_{n-1}^T gamma_{n-1} + R_u gamma_n^T gamma_n)] rho
///                    = P0^-1 rho0 - sum_n R_e sigma gamma_{n-1}^T (e_n - sigma u_{n-1}).
///   R_u = 0 drops the second row (plain RLS on the retrospective error).
///   The paper's printed update lacks the trailing P_k in P_{k+1} and prints rho_k where gamma_k
///   belongs in Gamma_k; both are corrected above (shared/rcac/README.md).
///
/// Safety: a tick whose det(S) is not > 0 and finite, or with any non-finite e, r, dt, S, rho
/// or P, or a non-positive diagonal of P, keeps none of its results: it resets rho to rho0 and P
/// to P0, clears the history, counts the reset and outputs 0 (the Joseph form tests the inputs
/// and det(S) before its inverse, the symmetric form everything once at the end). A run of bad
/// inputs counts one reset (and every bad tick as rejected). With lambda < 1 the division by lambda
/// is skipped while trace(P) would exceed trace(P0), which bounds covariance wind-up under weak
/// excitation. Switching on (enabled after a tick with enabled = false, or the first tick) starts
/// from P0 / rho0 with an empty history; off gives u = 0 and keeps nothing. The re-initialisation
/// is done when the channel stops (and by configure() while it is off), not on the switch-on tick.
template <typename Scalar>
class RcacChannel {
 public:
  using Vec = Eigen::Matrix<Scalar, 4, 1>;
  using Mat = Eigen::Matrix<Scalar, 4, 4>;
  using Config = RcacChannelConfig<Scalar>;

  RcacChannel() {
    derive();
    reinitialise();
  }
  /// An invalid `c` leaves the defaults in place; use configure() to learn why it was rejected.
  explicit RcacChannel(const Config& c) {
    if (validate(c) == RcacConfigError::None) cfg_ = c;
    derive();
    reinitialise();
  }

  /// Validates, then takes the new hyper-parameters from the next tick; learned gains are kept
  /// while running (P0 and rho0 apply at the next re-initialisation, at once while off). A
  /// rejected config changes nothing.
  RcacConfigError configure(const Config& c) {
    const RcacConfigError err = validate(c);
    if (err == RcacConfigError::None) {
      cfg_ = c;
      derive();
      // Off, the channel waits at P0 / rho0 for its switch-on: the new ones take effect.
      if (!running_) reinitialise();
      lam_trace_p0_ = cfg_.lambda * trace_p0_;  // trace(P0) of the last re-initialisation
      // The kept P_k gamma_{k-1} is the two-row symmetric update's by-product; the next tick may
      // use it after a change of form or of R_u, so it is recomputed here, off the tick.
      for (int i = 0; i < 4; ++i) {
        Scalar h = Scalar(0);
        for (int j = 0; j < 4; ++j) h += p_[packed(i, j)] * g1_(j);
        pg1_[i] = h;
      }
    }
    return err;
  }

  /// One tick. e: performance variable (setpoint - measured), r: setpoint, dt: s since the
  /// previous tick. Returns u_k (0 when off or on a fault).
  FC_RCAC_INLINE Scalar step(Scalar e, Scalar r, Scalar dt, bool enabled) {
    log_.z = static_cast<float>(e);
    if (!enabled) {
      // Off keeps nothing: back to P0 / rho0 on the switch-off tick (it does no update), so the
      // switch-on tick, which does, pays nothing extra.
      if (running_) reinitialise();
      running_ = false;
      u_ = Scalar(0);
      log_.zhat = 0.0F;
      return u_;
    }
    running_ = true;
    // The default configuration has its own instance without run-time switches; the inputs are
    // checked inside the update, with its own results (one test per tick).
    if (plain_) return update_sequential<true, false>(e, r, dt);
    return update_configured(e, r, dt);
  }

  /// Back to P0 / rho0 with an empty history (not counted as a fault). Cheap (it runs on the
  /// switch-off tick and after a fault): what follows from the configuration alone is derive()'s.
  void reinitialise() {
    const Scalar p0 = cfg_.p0;
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      rho_(i) = cfg_.rho0[static_cast<std::size_t>(i)];
      FC_RCAC_UNROLL
      for (int j = i; j < 4; ++j) p_[packed(i, j)] = i == j ? p0 : Scalar(0);
      g1_(i) = Scalar(0);
      pg1_[i] = Scalar(0);
    }
    trace_p0_ = Scalar(4) * p0;
    lam_trace_p0_ = cfg_.lambda * trace_p0_;
    e1_ = e2_ = nu1_ = u_ = Scalar(0);
    steps_ = 0;
  }

  const Config& config() const { return cfg_; }
  const Vec& rho() const { return rho_; }
  /// The covariance P (kept as its upper triangle; the full matrix is built on request).
  Mat covariance() const {
    Mat m;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m(i, j) = p_[packed(i, j)];
    }
    return m;
  }
  Scalar u() const { return u_; }
  Scalar integrator() const { return nu1_; }
  bool running() const { return running_; }
  std::uint32_t resets() const { return resets_; }
  std::uint32_t rejected() const { return rejected_; }
  std::uint32_t steps() const { return steps_; }

  /// The per-tick log record (z, zhat, u, rho, trace P, counters) of the last tick.
  RcacLogRecord log() const {
    RcacLogRecord r = log_;
    r.enabled = running_;          // whether the last tick ran (kept once, not in the record)
    r.u = static_cast<float>(u_);  // 0 when off or after a fault, as u_
    for (int i = 0; i < 4; ++i) r.rho[static_cast<std::size_t>(i)] = static_cast<float>(rho_(i));
    Scalar trace = Scalar(0);
    for (int i = 0; i < 4; ++i) trace += p_[packed(i, i)];
    r.trace_p = static_cast<float>(trace);
    r.resets = resets_;
    r.rejected = rejected_;
    r.steps = steps_;
    return r;
  }

 private:
  /// P is symmetric: its upper triangle, row by row (00 01 02 03 11 12 13 22 23 33).
  static constexpr int kPackedSize = 10;
  static constexpr int packed(int i, int j) {
    const int lo = i < j ? i : j;
    const int hi = i < j ? j : i;
    return lo * 4 - lo * (lo - 1) / 2 + (hi - lo);
  }
  static_assert(packed(0, 0) == 0 && packed(0, 3) == 3 && packed(1, 1) == 4 && packed(3, 2) == 8 &&
                packed(3, 3) == kPackedSize - 1);

  /// Every configuration but the default one: the input check first for the Joseph form (its
  /// update does not test them again), the sequential form with its run-time switches.
  FC_RCAC_NOINLINE Scalar update_configured(Scalar e, Scalar r, Scalar dt) {
    if (cfg_.covariance == RcacCovarianceForm::Joseph) {
      if (!rcac_all_finite(e, r, dt) || dt < Scalar(0)) {
        ++rejected_;
        fault();
        return u_;
      }
      return two_rows_ ? update_joseph<true>(e, r, dt) : update_joseph<false>(e, r, dt);
    }
    return two_rows_ ? update_sequential<true, true>(e, r, dt)
                     : update_sequential<false, true>(e, r, dt);
  }

  /// The symmetric update, inputs included, as two rank-one RLS steps: the block update with
  /// R = diag(R_e, R_u) equals processing Gamma's rows one after the other (the measurement noise
  /// lambda R^-1 is diagonal), with lambda applied once at the end:
  ///   row a = sigma gamma_{k-1}: h = P a, s = lambda / R_e + a h, k = h / s,
  ///                              rho -= k ehat, P -= k h^T
  ///   row b = gamma_k (R_u > 0): the same on the updated rho and P, residual gamma_k rho.
  /// det(S) > 0 is s_a > 0 and s_b > 0 (s_b is S's Schur complement). After the b row,
  /// P_{k+1} gamma_k = h_b lambda R_u^-1 / s_b (divided by lambda with it), which is the next
  /// tick's P gamma_{k-1}: the 4x4 product for the a row is left out (kept in pg1_).
  /// kConfigured: the regressor mask and the forgetting factor are tested at run time; without
  /// it (the default configuration: all terms, lambda = 1) neither exists.
  /// Fully unrolled loops over the packed upper triangle: the 250 Hz hot path (5 channels).
  template <bool kTwoRows, bool kConfigured>
  Scalar update_sequential(Scalar e, Scalar r, Scalar dt) {
    Scalar g[4] = {e1_, nu1_, e1_ - e2_, r};  // gamma_k
    if (kConfigured && partial_terms_) {
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) g[i] *= mask_(i);
    }
    const Scalar sigma = sigma_;
    Scalar rho[4];
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) rho[i] = rho_(i);
    Scalar p[kPackedSize];
    FC_RCAC_UNROLL
    for (int k = 0; k < kPackedSize; ++k) p[k] = p_[k];
    // Row a = sigma gamma_{k-1}. With q = P gamma_{k-1} and sigma^2 = 1: a P a = gamma_{k-1} q,
    // the gain is sigma q / s_a and the covariance step q q^T / s_a, so sigma only scales ehat.
    Scalar q[4];
    if constexpr (kTwoRows) {
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) q[i] = pg1_[i];
    } else {
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) {
        q[i] = p[packed(i, 0)] * g1_(0);
        FC_RCAC_UNROLL
        for (int j = 1; j < 4; ++j) q[i] += p[packed(i, j)] * g1_(j);
      }
    }
    // Sums start from their first product: "0 + x" is not free without -ffast-math.
    Scalar u_raw = g[0] * rho[0];
    Scalar g1_rho = g1_(0) * rho[0];
    Scalar s_a = lam_rinv_e_;
    FC_RCAC_UNROLL
    for (int i = 1; i < 4; ++i) {
      u_raw += g[i] * rho[i];
      g1_rho += g1_(i) * rho[i];
    }
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) s_a += g1_(i) * q[i];
    const Scalar u = rcac_clamp(u_raw, cfg_.u_max);
    // ehat_k(rho_k) = e + sigma (gamma_{k-1} rho - u_{k-1})
    const Scalar ehat = e + sigma * (g1_rho - u_);
    // No test before the end: a fault of any kind discards the whole tick's results, so the
    // update runs through and one test at the end decides (a bad s_a only makes rho and P bad).
    {
      const Scalar inv_s = Scalar(1) / s_a;
      const Scalar t = sigma * ehat * inv_s;
      Scalar k[4];  // q / s_a
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) {
        k[i] = q[i] * inv_s;
        rho[i] -= q[i] * t;
      }
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) {
        FC_RCAC_UNROLL
        for (int j = i; j < 4; ++j) p[packed(i, j)] -= k[i] * q[j];
      }
    }
    // What must be finite, as one sum (x - x is NaN for NaN and +-Inf, and so is a sum holding
    // one; a sum that overflows counts as a fault too). e reaches ehat and r reaches u_raw
    // (r rho_3, and Inf * 0 is NaN), so they are not added again; dt is.
    Scalar finite = (dt + s_a) + (ehat + u_raw);
    // What must be positive: s_a, s_b and P's diagonal (min of them; a NaN is the sum's).
    Scalar low = s_a;
    [[maybe_unused]] Scalar kb[4];  // the b row's gain
    if constexpr (kTwoRows) {
      Scalar hb[4];  // P b, b = gamma_k, on the P after the a row
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) {
        hb[i] = p[packed(i, 0)] * g[0];
        FC_RCAC_UNROLL
        for (int j = 1; j < 4; ++j) hb[i] += p[packed(i, j)] * g[j];
      }
      Scalar s_b = lam_rinv_u_;
      Scalar resid = g[0] * rho[0];  // gamma_k rho after the a row
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) s_b += g[i] * hb[i];
      FC_RCAC_UNROLL
      for (int i = 1; i < 4; ++i) resid += g[i] * rho[i];
      const Scalar inv_s = Scalar(1) / s_b;
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) {
        kb[i] = hb[i] * inv_s;
        rho[i] -= kb[i] * resid;
      }
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) {
        FC_RCAC_UNROLL
        for (int j = i; j < 4; ++j) p[packed(i, j)] -= kb[i] * hb[j];
      }
      finite += s_b;
      low = rcac_min(low, s_b);
    }
    finite += (rho[0] + rho[1]) + (rho[2] + rho[3]);
    FC_RCAC_UNROLL
    for (int k = 0; k < kPackedSize; ++k) finite += p[k];
    low = rcac_min(low, rcac_min(rcac_min(p[packed(0, 0)], p[packed(1, 1)]),
                                 rcac_min(p[packed(2, 2)], p[packed(3, 3)])));
    if (!(finite - finite == Scalar(0)) || !(low > Scalar(0)) || !(dt >= Scalar(0))) {
      return reject_or_fault(e, r, dt);
    }
    bool unwind = false;
    if constexpr (kConfigured) {
      const Scalar trace = p[packed(0, 0)] + p[packed(1, 1)] + p[packed(2, 2)] + p[packed(3, 3)];
      unwind = forgetting_ && trace < lam_trace_p0_;
      if (unwind) {
        FC_RCAC_UNROLL
        for (int k = 0; k < kPackedSize; ++k) p[k] *= inv_lambda_;
      }
    }
    FC_RCAC_UNROLL
    for (int k = 0; k < kPackedSize; ++k) p_[k] = p[k];
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) rho_(i) = rho[i];
    if constexpr (kTwoRows) {
      // P_{k+1} gamma_k = lambda R_u^-1 kb (over lambda when P is divided by it).
      const Scalar c = unwind ? rinv_u_ : lam_rinv_u_;
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) pg1_[i] = c * kb[i];
    }

    return accept_step(e, dt, g, u, ehat);
  }

  /// The end of a tick that failed the sequential form's one test: a bad input (e, r or dt not
  /// finite, or dt < 0) is counted as rejected, then every fault resets. Off the hot path.
  FC_RCAC_NOINLINE Scalar reject_or_fault(Scalar e, Scalar r, Scalar dt) {
    if (!rcac_all_finite(e, r, dt) || dt < Scalar(0)) ++rejected_;
    fault();
    return u_;
  }

  /// The smaller of a and b (the other one when one is NaN: NaN is the finite test's part).
  static Scalar rcac_min(Scalar a, Scalar b) { return std::fmin(a, b); }

  /// The Joseph-form update after the input checks (the block form: S, K = G S^-1 and the
  /// explicit (I - K Gamma) P (I - K Gamma)^T + K lambda R^-1 K^T). kTwoRows: R_u > 0, Gamma has
  /// the control row gamma_k (b = gamma_k); otherwise b = 0 and everything that multiplies it is
  /// left out.
  template <bool kTwoRows>
  Scalar update_joseph(Scalar e, Scalar r, Scalar dt) {
    Scalar g[4] = {e1_, nu1_, e1_ - e2_, r};  // gamma_k
    if (partial_terms_) {
      FC_RCAC_UNROLL
      for (int i = 0; i < 4; ++i) g[i] *= mask_(i);
    }
    const Scalar sigma = sigma_;
    Scalar a[4];  // first row of Gamma_k: sigma gamma_{k-1}
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) a[i] = sigma * g1_(i);
    // Sums start from their first product: "0 + x" is not free without -ffast-math.
    Scalar u_raw = g[0] * rho_(0);
    Scalar a_rho = a[0] * rho_(0);
    FC_RCAC_UNROLL
    for (int i = 1; i < 4; ++i) {
      u_raw += g[i] * rho_(i);
      a_rho += a[i] * rho_(i);
    }
    const Scalar u = rcac_clamp(u_raw, cfg_.u_max);
    const Scalar ehat =
        e + a_rho - sigma * u_;  // ehat_k(rho_k) = e + sigma (gamma_{k-1} rho - u_{k-1})
    // Second row of Gamma_k: b = gamma_k, whose residual gamma_k rho_k is u_raw.

    Scalar p[kPackedSize];
    FC_RCAC_UNROLL
    for (int k = 0; k < kPackedSize; ++k) p[k] = p_[k];
    Scalar ga[4], gb[4];  // columns of G = P Gamma^T
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      ga[i] = p[packed(i, 0)] * a[0];
      gb[i] = kTwoRows ? p[packed(i, 0)] * g[0] : Scalar(0);
      FC_RCAC_UNROLL
      for (int j = 1; j < 4; ++j) {
        ga[i] += p[packed(i, j)] * a[j];
        if constexpr (kTwoRows) gb[i] += p[packed(i, j)] * g[j];
      }
    }
    const Scalar lam = cfg_.lambda;
    Scalar s11 = lam * rinv_e_, s12 = Scalar(0), s22 = lam * rinv_u_;  // S = lambda R^-1 + Gamma G
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      s11 += a[i] * ga[i];
      if constexpr (kTwoRows) {
        s12 += a[i] * gb[i];
        s22 += g[i] * gb[i];
      }
    }
    const Scalar det = kTwoRows ? s11 * s22 - s12 * s12 : s11;
    if (!rcac_finite(det) || !(det > Scalar(0)) || !rcac_finite(ehat) || !rcac_finite(u_raw)) {
      fault();
      return u_;
    }
    const Scalar inv_det = Scalar(1) / det;
    Scalar ka[4], kb[4];  // K = G S^-1, S^-1 = [s22 -s12; -s12 s11] / det (1 / s11 for one row)
    Scalar check = Scalar(0);
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      if constexpr (kTwoRows) {
        ka[i] = (s22 * ga[i] - s12 * gb[i]) * inv_det;
        kb[i] = (s11 * gb[i] - s12 * ga[i]) * inv_det;
        rho_(i) -= ka[i] * ehat + kb[i] * u_raw;
      } else {
        ka[i] = ga[i] * inv_det;
        kb[i] = Scalar(0);
        rho_(i) -= ka[i] * ehat;
      }
      check += rho_(i);
    }
    {
      // One struct for the non-inlined Joseph step.
      JosephTerms t;
      for (int i = 0; i < 4; ++i) {
        t.ka[i] = ka[i];
        t.kb[i] = kb[i];
        t.a[i] = a[i];
        t.b[i] = kTwoRows ? g[i] : Scalar(0);
        t.ga[i] = ga[i];
        t.gb[i] = gb[i];
      }
      for (int k = 0; k < kPackedSize; ++k) t.p[k] = p[k];
      joseph_update(t);
      for (int k = 0; k < kPackedSize; ++k) p[k] = t.p[k];
    }
    const Scalar trace = p[packed(0, 0)] + p[packed(1, 1)] + p[packed(2, 2)] + p[packed(3, 3)];
    const Scalar min_diag = std::min(std::min(p[packed(0, 0)], p[packed(1, 1)]),
                                     std::min(p[packed(2, 2)], p[packed(3, 3)]));
    FC_RCAC_UNROLL
    for (int k = 0; k < kPackedSize; ++k) check += p[k];
    if (!rcac_finite(check) || !(min_diag > Scalar(0))) {
      fault();
      return u_;
    }
    const bool unwind = forgetting_ && trace < lam_trace_p0_;
    FC_RCAC_UNROLL
    for (int k = 0; k < kPackedSize; ++k) p_[k] = unwind ? p[k] * inv_lambda_ : p[k];

    return accept_step(e, dt, g, u, ehat);
  }

  /// The end of an accepted step (both update forms): shift the regressor history, keep the
  /// output, log it.
  [[gnu::always_inline]] Scalar accept_step(Scalar e, Scalar dt, const Scalar (&g)[4], Scalar u,
                                            Scalar ehat) {
    e2_ = e1_;
    e1_ = e;
    nu1_ = rcac_clamp(nu1_ + e * dt, cfg_.nu_max);
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) g1_(i) = g[i];
    u_ = u;
    faulted_ = false;
    ++steps_;

    log_.zhat = static_cast<float>(ehat);
    return u;
  }

  /// Constants that follow from the configuration, computed once instead of every tick.
  void derive() {
    partial_terms_ = (cfg_.terms & kRcacAllTerms) != kRcacAllTerms;
    for (int i = 0; i < 4; ++i) mask_(i) = ((cfg_.terms >> i) & 1U) != 0U ? Scalar(1) : Scalar(0);
    two_rows_ = cfg_.r_u > Scalar(0);
    sigma_ = Scalar(cfg_.sigma);
    rinv_e_ = Scalar(1) / cfg_.r_e;
    rinv_u_ = two_rows_ ? Scalar(1) / cfg_.r_u : Scalar(1);  // unused with one row
    inv_lambda_ = Scalar(1) / cfg_.lambda;
    forgetting_ = cfg_.lambda < Scalar(1);
    lam_rinv_e_ = cfg_.lambda * rinv_e_;
    lam_rinv_u_ = cfg_.lambda * rinv_u_;
    plain_ = cfg_.covariance == RcacCovarianceForm::Symmetric && two_rows_ && !partial_terms_ &&
             !forgetting_;
  }

  /// P <- (I - K Gamma) P (I - K Gamma)^T + K (lambda R^-1) K^T, on the upper triangle of `p`.
  /// (I - K Gamma) P = P - K G^T is formed first; the product with (I - K Gamma)^T is then
  /// explicit, which is what keeps the result positive semidefinite under rounding.
  struct JosephTerms {
    Scalar p[kPackedSize];  ///< in: P_k; out: P_{k+1} (before the lambda division)
    Scalar ka[4], kb[4];    ///< K
    Scalar a[4], b[4];      ///< rows of Gamma_k
    Scalar ga[4], gb[4];    ///< G = P Gamma^T
  };
  [[gnu::noinline]] void joseph_update(JosephTerms& t) const {
    const auto& ka = t.ka;
    const auto& kb = t.kb;
    const auto& a = t.a;
    const auto& b = t.b;
    const auto& ga = t.ga;
    const auto& gb = t.gb;
    auto& p = t.p;
    Scalar m[4][4];  // M = P - K G^T (not symmetric)
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) m[i][j] = p[packed(i, j)] - ka[i] * ga[j] - kb[i] * gb[j];
    }
    Scalar ma[4], mb[4];  // M Gamma^T
    for (int i = 0; i < 4; ++i) {
      ma[i] = Scalar(0);
      mb[i] = Scalar(0);
      for (int j = 0; j < 4; ++j) {
        ma[i] += m[i][j] * a[j];
        mb[i] += m[i][j] * b[j];
      }
    }
    const Scalar we = cfg_.lambda * rinv_e_, wu = cfg_.lambda * rinv_u_;
    // P' = M - (M Gamma^T) K^T + K (lambda R^-1) K^T
    for (int i = 0; i < 4; ++i) {
      for (int j = i; j < 4; ++j) {
        p[packed(i, j)] =
            m[i][j] - ma[i] * ka[j] - mb[i] * kb[j] + we * ka[i] * ka[j] + wu * kb[i] * kb[j];
      }
    }
  }

  void fault() {
    // One reset per run of faults: a channel already back at P0/rho0 is not reset again.
    if (!faulted_) ++resets_;
    faulted_ = true;
    reinitialise();
    log_.zhat = 0.0F;
  }

  Config cfg_{};
  Vec mask_ = Vec::Ones();
  Vec rho_ = Vec::Zero();
  Scalar p_[kPackedSize] = {1, 0, 0, 0, 1, 0, 0, 1, 0, 1};  ///< P, upper triangle (packed())
  Scalar trace_p0_ = Scalar(4);      ///< trace(P0) of the last re-initialisation
  Scalar lam_trace_p0_ = Scalar(4);  ///< lambda trace(P0): the unwinding bound
  bool forgetting_ = false;          ///< lambda < 1
  bool two_rows_ = true;             ///< R_u > 0: Gamma has the control row
  bool partial_terms_ = false;       ///< some regressor terms are switched off (mask applied)
  bool plain_ = true;  ///< symmetric form, R_u > 0, all terms, lambda = 1: the default instance
  Scalar sigma_ = Scalar(-1);      ///< cfg_.sigma as a Scalar
  Scalar rinv_e_ = Scalar(1);      ///< 1 / R_e
  Scalar rinv_u_ = Scalar(1);      ///< 1 / R_u (1 when R_u = 0)
  Scalar inv_lambda_ = Scalar(1);  ///< 1 / lambda
  Scalar lam_rinv_e_ = Scalar(1);  ///< lambda / R_e
  Scalar lam_rinv_u_ = Scalar(1);  ///< lambda / R_u
  Vec g1_ = Vec::Zero();           ///< gamma_{k-1}
  Scalar pg1_[4] = {0, 0, 0, 0};   ///< P_k gamma_{k-1} (two-row symmetric form keeps it current)
  Scalar e1_ = Scalar(0);          ///< e_{k-1}
  Scalar e2_ = Scalar(0);          ///< e_{k-2}
  Scalar nu1_ = Scalar(0);         ///< nu_{k-1}
  Scalar u_ = Scalar(0);           ///< u_k, the last output: u_{k-1} of the next tick (0 when off)
  bool running_ = false;
  bool faulted_ = false;
  std::uint32_t resets_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t steps_ = 0;
  RcacLogRecord log_{};
};

}  // namespace fc

#undef FC_RCAC_UNROLL
#undef FC_RCAC_INLINE
#undef FC_RCAC_NOINLINE
