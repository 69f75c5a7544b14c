// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

/// The four regressor terms of the paper's PID+FF form, gamma_k = [e_{k-1}, nu_{k-1},
/// e_{k-1} - e_{k-2}, r_k]; a channel's `terms` mask selects any subset by these bits.
enum class RcacTerm : std::uint8_t {
  Proportional = 0,  ///< e_{k-1}
  Integral = 1,      ///< nu_{k-1}, the bounded integral of e (units of e times s)
  Derivative = 2,    ///< e_{k-1} - e_{k-2} (a difference, not divided by dt)
  Feedforward = 3,   ///< r_k, the setpoint fed forward
};

inline constexpr int kRcacTermCount = 4;

constexpr std::uint8_t rcac_term_bit(RcacTerm t) {
  return static_cast<std::uint8_t>(1U << static_cast<unsigned>(t));
}

/// Every term on: the paper's full regressor.
inline constexpr std::uint8_t kRcacAllTerms = 0x0F;
/// Proportional + integral: the regressor of the public PX4 fixed-wing RCAC ([z, integral z]).
inline constexpr std::uint8_t kRcacPiTerms =
    rcac_term_bit(RcacTerm::Proportional) | rcac_term_bit(RcacTerm::Integral);

}  // namespace fc
