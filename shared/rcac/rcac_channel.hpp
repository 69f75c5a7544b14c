// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "shared/rcac/rcac_channel_config.hpp"
#include "shared/rcac/rcac_log_record.hpp"
#include "shared/rcac/rcac_mix.hpp"
#include "shared/rcac/rcac_term.hpp"

// The per-tick loops have 4 (or fewer) iterations; unrolled they are straight-line FPU code.
#if defined(__GNUC__)
#define FC_RCAC_UNROLL _Pragma("GCC unroll 4")
#else
#define FC_RCAC_UNROLL
#endif

namespace fc {

/// Retrospective Cost Adaptive Control for one SISO loop (SPEC.md "RCAC"; paper section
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
///   belongs in Gamma_k; both are corrected above (SPEC.md).
///
/// Safety: the 2x2 inverse is skipped unless det(S) > 0 and finite; any non-finite e, r, dt,
/// S, rho or P, or a non-positive diagonal of P, resets rho to rho0 and P to P0, clears the
/// history, counts the reset and outputs 0. A run of bad inputs counts one reset (and every
/// bad tick as rejected). With lambda < 1 the division by lambda is skipped while trace(P) would
/// exceed trace(P0), which bounds covariance wind-up under weak excitation.
/// Switching on (enabled after a tick with enabled = false, or the first tick) re-initialises;
/// off gives u = 0 and keeps nothing.
template <typename Scalar>
class RcacChannel {
 public:
  using Vec = Eigen::Matrix<Scalar, 4, 1>;
  using Mat = Eigen::Matrix<Scalar, 4, 4>;
  using Config = RcacChannelConfig<Scalar>;

  RcacChannel() { reinitialise(); }
  /// An invalid `c` leaves the defaults in place; use configure() to learn why it was rejected.
  explicit RcacChannel(const Config& c) {
    if (validate(c) == RcacConfigError::None) cfg_ = c;
    reinitialise();
  }

  /// Validates, then takes the new hyper-parameters from the next tick; learned gains are kept
  /// (P0 and rho0 apply at the next re-initialisation). A rejected config changes nothing.
  RcacConfigError configure(const Config& c) {
    const RcacConfigError err = validate(c);
    if (err == RcacConfigError::None) {
      cfg_ = c;
      derive();
    }
    return err;
  }

  /// One tick. e: performance variable (setpoint - measured), r: setpoint, dt: s since the
  /// previous tick. Returns u_k (0 when off or on a fault).
  Scalar step(Scalar e, Scalar r, Scalar dt, bool enabled) {
    log_.enabled = enabled;
    log_.z = static_cast<float>(e);
    if (!enabled) {
      running_ = false;
      u_ = Scalar(0);
      log_.u = 0.0F;
      log_.zhat = 0.0F;
      return u_;
    }
    if (!running_) {
      reinitialise();
      running_ = true;
    }
    if (!rcac_finite(e) || !rcac_finite(r) || !rcac_finite(dt) || dt < Scalar(0)) {
      ++rejected_;
      fault();
      return u_;
    }

    // Plain loops over the 4x4 (fully unrolled by the compiler): this is the 250 Hz hot path.
    Scalar g[4] = {e1_, nu1_, e1_ - e2_, r};  // gamma_k
    Scalar u_raw = Scalar(0);
    Scalar g1_rho = Scalar(0);
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      g[i] *= mask_(i);
      u_raw += g[i] * rho_(i);
      g1_rho += g1_(i) * rho_(i);
    }
    const Scalar u = std::clamp(u_raw, -cfg_.u_max, cfg_.u_max);

    // Gamma_k rows: a = sigma gamma_{k-1}, b = gamma_k (or 0 when R_u = 0).
    const Scalar sigma = Scalar(cfg_.sigma);
    Scalar a[4], b[4];
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      a[i] = sigma * g1_(i);
      b[i] = weigh_u_ * g[i];
    }
    const Scalar ehat = e + sigma * (g1_rho - u1_);  // ehat_k(rho_k)
    const Scalar v = weigh_u_ * u_raw;                // gamma_k rho_k (second row residual)

    Scalar ga[4], gb[4];  // columns of G = P Gamma^T
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      ga[i] = Scalar(0);
      gb[i] = Scalar(0);
      FC_RCAC_UNROLL
      for (int j = 0; j < 4; ++j) {
        ga[i] += P_(i, j) * a[j];
        gb[i] += P_(i, j) * b[j];
      }
    }
    const Scalar lam = cfg_.lambda;
    Scalar s11 = lam * rinv_e_, s12 = Scalar(0), s22 = lam * rinv_u_;  // S = lambda R^-1 + Gamma G
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      s11 += a[i] * ga[i];
      s12 += a[i] * gb[i];
      s22 += b[i] * gb[i];
    }
    const Scalar det = s11 * s22 - s12 * s12;
    if (!rcac_finite(det) || !(det > Scalar(0)) || !rcac_finite(ehat) || !rcac_finite(v)) {
      fault();
      return u_;
    }
    const Scalar inv_det = Scalar(1) / det;
    Scalar ka[4], kb[4];  // K = G S^-1, S^-1 = [s22 -s12; -s12 s11] / det
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      ka[i] = (s22 * ga[i] - s12 * gb[i]) * inv_det;
      kb[i] = (s11 * gb[i] - s12 * ga[i]) * inv_det;
    }

    // Updated in place: a fault below re-initialises both anyway.
    Scalar check = Scalar(0);
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      rho_(i) -= ka[i] * ehat + kb[i] * v;
      check += rho_(i);
    }
    if (cfg_.covariance == RcacCovarianceForm::Joseph) {
      joseph_update(ka, kb, a, b, ga, gb);
    } else {
      // P - K G^T = P - G S^-1 G^T; the upper triangle is computed and mirrored.
      FC_RCAC_UNROLL
      for (int j = 0; j < 4; ++j) {
        FC_RCAC_UNROLL
        for (int i = 0; i <= j; ++i) {
          const Scalar pij = P_(i, j) - ka[i] * ga[j] - kb[i] * gb[j];
          P_(i, j) = pij;
          P_(j, i) = pij;
        }
      }
    }
    Scalar trace = Scalar(0), min_diag = P_(0, 0);
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      trace += P_(i, i);
      min_diag = std::min(min_diag, P_(i, i));
      FC_RCAC_UNROLL
      for (int j = i; j < 4; ++j) check += P_(i, j);
    }
    if (lam < Scalar(1) && trace < lam * trace_p0_) P_ /= lam;
    if (!rcac_finite(check) || !(min_diag > Scalar(0))) {
      fault();
      return u_;
    }

    e2_ = e1_;
    e1_ = e;
    nu1_ = std::clamp(nu1_ + e * dt, -cfg_.nu_max, cfg_.nu_max);
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) g1_(i) = g[i];
    u1_ = u;
    u_ = u;
    faulted_ = false;
    ++steps_;

    log_.zhat = static_cast<float>(ehat);
    log_.u = static_cast<float>(u);
    return u;
  }

  /// Back to P0 / rho0 with an empty history (not counted as a fault).
  void reinitialise() {
    derive();
    rho_ = Eigen::Map<const Vec>(cfg_.rho0.data());
    P_ = Mat::Identity() * cfg_.p0;
    trace_p0_ = Scalar(4) * cfg_.p0;
    g1_.setZero();
    e1_ = e2_ = nu1_ = u1_ = u_ = Scalar(0);
    steps_ = 0;
  }

  const Config& config() const { return cfg_; }
  const Vec& rho() const { return rho_; }
  const Mat& covariance() const { return P_; }
  Scalar u() const { return u_; }
  Scalar integrator() const { return nu1_; }
  bool running() const { return running_; }
  std::uint32_t resets() const { return resets_; }
  std::uint32_t rejected() const { return rejected_; }
  std::uint32_t steps() const { return steps_; }

  /// The per-tick log record (z, zhat, u, rho, trace P, counters) of the last tick.
  RcacLogRecord log() const {
    RcacLogRecord r = log_;
    for (int i = 0; i < 4; ++i) r.rho[static_cast<std::size_t>(i)] = static_cast<float>(rho_(i));
    r.trace_p = static_cast<float>(P_.trace());
    r.resets = resets_;
    r.rejected = rejected_;
    r.steps = steps_;
    return r;
  }

 private:
  /// Constants that follow from the configuration, computed once instead of every tick.
  void derive() {
    for (int i = 0; i < 4; ++i) mask_(i) = ((cfg_.terms >> i) & 1U) != 0U ? Scalar(1) : Scalar(0);
    weigh_u_ = cfg_.r_u > Scalar(0) ? Scalar(1) : Scalar(0);
    rinv_e_ = Scalar(1) / cfg_.r_e;
    rinv_u_ = cfg_.r_u > Scalar(0) ? Scalar(1) / cfg_.r_u : Scalar(1);  // any > 0 when b = 0
  }

  /// P <- (I - K Gamma) P (I - K Gamma)^T + K (lambda R^-1) K^T, then mirrored exactly.
  /// (I - K Gamma) P = P - K G^T is formed first; the product with (I - K Gamma)^T is then
  /// explicit, which is what keeps the result positive semidefinite under rounding.
  void joseph_update(const Scalar (&ka)[4], const Scalar (&kb)[4], const Scalar (&a)[4],
                     const Scalar (&b)[4], const Scalar (&ga)[4], const Scalar (&gb)[4]) {
    Scalar m[4][4];  // M = P - K G^T (not symmetric)
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      FC_RCAC_UNROLL
      for (int j = 0; j < 4; ++j) m[i][j] = P_(i, j) - ka[i] * ga[j] - kb[i] * gb[j];
    }
    Scalar ma[4], mb[4];  // M Gamma^T
    FC_RCAC_UNROLL
    for (int i = 0; i < 4; ++i) {
      ma[i] = Scalar(0);
      mb[i] = Scalar(0);
      FC_RCAC_UNROLL
      for (int j = 0; j < 4; ++j) {
        ma[i] += m[i][j] * a[j];
        mb[i] += m[i][j] * b[j];
      }
    }
    const Scalar we = cfg_.lambda * rinv_e_, wu = cfg_.lambda * rinv_u_;
    // P' = M - (M Gamma^T) K^T + K (lambda R^-1) K^T; the upper triangle, mirrored.
    FC_RCAC_UNROLL
    for (int j = 0; j < 4; ++j) {
      FC_RCAC_UNROLL
      for (int i = 0; i <= j; ++i) {
        const Scalar pij = m[i][j] - ma[i] * ka[j] - mb[i] * kb[j] + we * ka[i] * ka[j] +
                           wu * kb[i] * kb[j];
        P_(i, j) = pij;
        P_(j, i) = pij;
      }
    }
  }

  void fault() {
    // One reset per run of faults: a channel already back at P0/rho0 is not reset again.
    if (!faulted_) ++resets_;
    faulted_ = true;
    reinitialise();
    log_.u = 0.0F;
    log_.zhat = 0.0F;
  }

  Config cfg_{};
  Vec mask_ = Vec::Ones();
  Vec rho_ = Vec::Zero();
  Mat P_ = Mat::Identity();
  Scalar trace_p0_ = Scalar(4);
  Scalar weigh_u_ = Scalar(1);  ///< 1 when R_u > 0, else 0 (drops the second row of Gamma)
  Scalar rinv_e_ = Scalar(1);   ///< 1 / R_e
  Scalar rinv_u_ = Scalar(1);   ///< 1 / R_u (1 when R_u = 0)
  Vec g1_ = Vec::Zero();  ///< gamma_{k-1}
  Scalar e1_ = Scalar(0);   ///< e_{k-1}
  Scalar e2_ = Scalar(0);   ///< e_{k-2}
  Scalar nu1_ = Scalar(0);  ///< nu_{k-1}
  Scalar u1_ = Scalar(0);   ///< u_{k-1}
  Scalar u_ = Scalar(0);    ///< u_k, last output
  bool running_ = false;
  bool faulted_ = false;
  std::uint32_t resets_ = 0;
  std::uint32_t rejected_ = 0;
  std::uint32_t steps_ = 0;
  RcacLogRecord log_{};
};

}  // namespace fc

#undef FC_RCAC_UNROLL
