// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/rcac/rcac_attitude_config.hpp"
#include "shared/rcac/rcac_axis.hpp"
#include "shared/rcac/rcac_channel.hpp"
#include "shared/rcac/rcac_log_record.hpp"

namespace fc {

/// Angle-loop RCAC outputs, added to the Euler-rate setpoints before the Euler -> body
/// conversion (paper eqs. rcacptch, rcacroll; no alpha on these loops).
struct AngleAugment {
  float u_phi = 0.0F;    ///< roll, rad/s, added to the roll Euler-rate setpoint
  float u_theta = 0.0F;  ///< pitch, rad/s, added to the pitch Euler-rate setpoint
};

/// Rate-loop RCAC outputs, added to the normalised rate-loop outputs (paper eq. rcacacc).
struct RateAugment {
  float u_p = 0.0F;  ///< roll torque demand, [-1, 1] scale
  float u_q = 0.0F;  ///< pitch torque demand
  float u_r = 0.0F;  ///< yaw torque demand
};

/// RCAC on PX4's fixed-wing attitude controller: five float channels. The application calls
/// angle_step() before the angle loop's Euler -> body conversion (u added to the Euler-rate
/// setpoints) and rate_step() after the rate loop, every 250 Hz tick, mixing the rate loops as
/// out = alpha(axis) * PID + u. With RCAC off every u is 0 and alpha() is 1, so the PID path is
/// unchanged.
class RcacAttitudeAugmentation {
 public:
  RcacAttitudeAugmentation() { derive(); }
  explicit RcacAttitudeAugmentation(const RcacAttitudeConfig& c) {
    derive();
    (void)configure(c);
  }

  /// Validates every channel first; on a problem changes nothing and returns it (and which
  /// channel via `bad_axis`). Learned gains survive a reconfiguration.
  RcacConfigError configure(const RcacAttitudeConfig& c, RcacAxis* bad_axis = nullptr);

  /// Angle loops. e_*: angle error setpoint - measured (rad), r_*: angle setpoint (rad),
  /// dt: s since the last tick, enabled: the application's switch (e.g. flying, not landed).
  AngleAugment angle_step(float e_roll, float r_roll, float e_pitch, float r_pitch, float dt,
                          bool enabled);

  /// Rate loops. e_*: body-rate error setpoint - measured (rad/s, FRD), r_*: rate setpoint.
  RateAugment rate_step(float e_p, float r_p, float e_q, float r_q, float e_r, float r_r, float dt,
                        bool enabled);

  /// Mixing weight of a rate axis' PID output: the configured alpha while that channel runs,
  /// else 1. Always 1 for the angle axes (no alpha there).
  float alpha(RcacAxis axis) const { return alpha_[index_of(axis)]; }
  /// out = alpha(axis) * pid + u.
  float mix(RcacAxis axis, float pid, float u) const { return rcac_mix(alpha(axis), pid, u); }

  /// Whether `axis` ran on its last tick.
  bool active(RcacAxis axis) const { return active_[index_of(axis)]; }
  RcacLogRecord log(RcacAxis axis) const { return ch_[index_of(axis)].log(); }
  const RcacChannel<float>& channel(RcacAxis axis) const { return ch_[index_of(axis)]; }
  const RcacAttitudeConfig& config() const { return cfg_; }

 private:
  float step_axis(RcacAxis axis, float e, float r, float dt, bool enabled);
  /// What follows from the configuration alone (the per-axis switches), set when it changes.
  void derive();

  RcacAttitudeConfig cfg_{};
  std::array<RcacChannel<float>, kRcacAxisCount> ch_{};
  std::array<bool, kRcacAxisCount> active_{};
  std::array<bool, kRcacAxisCount> switched_on_{};  ///< master and channel switch both on
  std::array<float, kRcacAxisCount> alpha_{};       ///< alpha(axis) of the last tick
};

}  // namespace fc
