// SPDX-License-Identifier: MIT
#pragma once

namespace fc {

/// ECL's acceptance rule for the angle-loop time constants FW_R_TC / FW_P_TC: a value is taken only
/// if 0.1 s < tc < 3 s, otherwise the previous one stays (the initial one is 0.1 s).
inline constexpr float kAngleTcMinS = 0.1F;
inline constexpr float kAngleTcMaxS = 3.0F;
inline constexpr float kAngleTcInitialS = 0.1F;

constexpr float accept_time_constant(float requested_s, float previous_s) {
  return (requested_s > kAngleTcMinS && requested_s < kAngleTcMaxS) ? requested_s : previous_s;
}

}  // namespace fc
