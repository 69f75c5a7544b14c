// SPDX-License-Identifier: MIT
#pragma once

namespace fc {

/// The paper's mixing of a loop's PID output with its RCAC output: out = alpha * PID + u.
template <typename Scalar>
constexpr Scalar rcac_mix(Scalar alpha, Scalar pid, Scalar u) {
  return alpha * pid + u;
}

}  // namespace fc
