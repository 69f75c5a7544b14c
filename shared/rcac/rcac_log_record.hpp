// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

namespace fc {

/// One channel's state after a tick, for the log (float whatever the channel's scalar).
struct RcacLogRecord {
  float z = 0.0F;              ///< performance variable e_k (setpoint - measured) fed this tick
  float zhat = 0.0F;           ///< retrospective error ehat_k(rho_k) used by the update
  float u = 0.0F;              ///< RCAC output u_k, after the |u| limit; 0 when off
  std::array<float, 4> rho{};  ///< gains [Kp, Ki, Kd, Kff] after the update
  float trace_p = 0.0F;        ///< trace of the covariance P after the update
  std::uint32_t resets = 0;    ///< fault resets to P0/rho0 since construction
  std::uint32_t rejected = 0;  ///< ticks whose e, r or dt was not finite (or dt < 0)
  std::uint32_t steps = 0;     ///< updates since the last (re)initialisation
  bool enabled = false;        ///< channel switched on this tick
};

}  // namespace fc
