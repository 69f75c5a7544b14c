// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

#include "shared/rcac/rcac_term.hpp"

namespace fc {

/// How the covariance P is updated each tick (both keep P exactly symmetric).
enum class RcacCovarianceForm : std::uint8_t {
  Symmetric,  ///< P - G S^-1 G^T as two rank-one steps on the upper triangle (cheap; the default)
  Joseph,     ///< (I - K Gamma) P (I - K Gamma)^T + K (lambda R^-1) K^T (PSD by construction)
};

/// Why a configuration was rejected (the first problem found).
enum class RcacConfigError : std::uint8_t {
  None,
  P0,      ///< p0 must be finite and > 0
  Re,      ///< r_e must be finite and > 0
  Ru,      ///< r_u must be finite and >= 0 (0 drops the control-weight row)
  Lambda,  ///< lambda must be in (0, 1]
  Sigma,   ///< sigma must be -1 or +1
  Terms,   ///< terms mask must be a non-empty subset of the four terms (0x01..0x0F)
  UMax,    ///< u_max must be finite and > 0
  NuMax,   ///< nu_max must be finite and > 0
  Rho0,    ///< rho0 must be finite
  Alpha,   ///< alpha (mixing, set beside the channel) must be in [0, 1]
};

/// One RCAC channel's hyper-parameters. Scalar is float on target, double in tests.
template <typename Scalar>
struct RcacChannelConfig {
  Scalar p0 = Scalar(1);       ///< P0 = p0 * I, prior covariance of rho
  Scalar r_e = Scalar(1);      ///< R_e, weight of the retrospective error
  Scalar r_u = Scalar(0.001);  ///< R_u, weight of the control (gamma_k rho)^2; 0 = unweighted
  Scalar lambda = Scalar(1);   ///< forgetting factor in (0, 1]; 1 = none (PX4)
  std::int8_t sigma = -1;      ///< filter sigma q^-1: sign of the u -> e Markov parameter
  std::uint8_t terms = kRcacAllTerms;  ///< RcacTerm bits
  Scalar u_max = Scalar(1);            ///< |u| limit, units of the loop output
  Scalar nu_max = Scalar(1);           ///< |nu| limit of the integrator state, units of e times s
  std::array<Scalar, kRcacTermCount> rho0{};  ///< prior gains [Kp, Ki, Kd, Kff]
  RcacCovarianceForm covariance = RcacCovarianceForm::Symmetric;
};

template <typename Scalar>
constexpr bool rcac_finite(Scalar x) {
  // x - x is NaN for both NaN and +-Inf; written out so it stays usable in constexpr.
  return (x - x) == (x - x);
}

/// Whether every argument is finite, with one comparison: x - x is exactly 0 for a finite x and NaN
/// for NaN or +-Inf, so the sum of those is 0 exactly when all are finite.
template <typename Scalar, typename... More>
constexpr bool rcac_all_finite(Scalar x, More... more) {
  return ((x - x) + ... + (more - more)) == Scalar(0);
}

/// x limited to [-limit, limit] (limit > 0): std::clamp's result for every finite x, and a bound
/// for +-Inf; one instruction each way on the Cortex-M7's FPU (VMINNM / VMAXNM) where std::clamp
/// compares and selects twice. A NaN x gives a bound (std::clamp: NaN); a tick with a NaN output
/// is a fault, whose output is 0 anyway.
template <typename Scalar>
inline Scalar rcac_clamp(Scalar x, Scalar limit) {
  return std::fmax(std::fmin(x, limit), -limit);
}

/// Validate-then-use: returns the first problem, or None.
template <typename Scalar>
constexpr RcacConfigError validate(const RcacChannelConfig<Scalar>& c) {
  if (!rcac_finite(c.p0) || !(c.p0 > Scalar(0))) return RcacConfigError::P0;
  if (!rcac_finite(c.r_e) || !(c.r_e > Scalar(0))) return RcacConfigError::Re;
  if (!rcac_finite(c.r_u) || !(c.r_u >= Scalar(0))) return RcacConfigError::Ru;
  if (!rcac_finite(c.lambda) || !(c.lambda > Scalar(0)) || !(c.lambda <= Scalar(1))) {
    return RcacConfigError::Lambda;
  }
  if (c.sigma != -1 && c.sigma != 1) return RcacConfigError::Sigma;
  if (c.terms == 0 || (c.terms & ~kRcacAllTerms) != 0) return RcacConfigError::Terms;
  if (!rcac_finite(c.u_max) || !(c.u_max > Scalar(0))) return RcacConfigError::UMax;
  if (!rcac_finite(c.nu_max) || !(c.nu_max > Scalar(0))) return RcacConfigError::NuMax;
  for (Scalar g : c.rho0) {
    if (!rcac_finite(g)) return RcacConfigError::Rho0;
  }
  return RcacConfigError::None;
}

constexpr const char* to_string(RcacConfigError e) {
  switch (e) {
    case RcacConfigError::None:
      return "ok";
    case RcacConfigError::P0:
      return "P0 must be finite and > 0";
    case RcacConfigError::Re:
      return "R_e must be finite and > 0";
    case RcacConfigError::Ru:
      return "R_u must be finite and >= 0";
    case RcacConfigError::Lambda:
      return "lambda must be in (0, 1]";
    case RcacConfigError::Sigma:
      return "sigma must be -1 or +1";
    case RcacConfigError::Terms:
      return "terms mask must be in 1..15";
    case RcacConfigError::UMax:
      return "u_max must be finite and > 0";
    case RcacConfigError::NuMax:
      return "integrator limit must be finite and > 0";
    case RcacConfigError::Rho0:
      return "rho0 must be finite";
    case RcacConfigError::Alpha:
      return "alpha must be in [0, 1]";
  }
  return "unknown";
}

}  // namespace fc
