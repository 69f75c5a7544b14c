// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/core/angle_augmentation.hpp"
#include "shared/rcac/rcac_attitude_config.hpp"
#include "shared/rcac/rcac_axis.hpp"
#include "shared/rcac/rcac_channel.hpp"
#include "shared/rcac/rcac_log_record.hpp"
#include "shared/rcac/rcac_mix.hpp"

namespace fc {

/// One loop's RCAC input: its performance variable and its setpoint (fed forward).
struct RcacLoopInput {
  float error = 0.0F;     ///< e = setpoint - measured
  float setpoint = 0.0F;  ///< r
};

/// The angle loops' inputs of one tick: angles rad.
struct RcacAngleInput {
  RcacLoopInput roll{};
  RcacLoopInput pitch{};
  float dt_s = 0.0F;     ///< s since the last tick
  bool enabled = false;  ///< the application's switch (e.g. flying, not landed)
};

/// The rate loops' inputs of one tick: body rates rad/s, FRD.
struct RcacRateInput {
  RcacLoopInput p{};
  RcacLoopInput q{};
  RcacLoopInput r{};
  float dt_s = 0.0F;     ///< s since the last tick
  bool enabled = false;  ///< the application's switch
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
/// out = rcac_mix(alpha(axis), PID, u) = alpha * PID + u. With RCAC off every u is 0 and alpha() is
/// 1, so the PID path is unchanged.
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

  /// Angle loops (u_phi, u_theta added to the Euler-rate setpoints; no alpha there).
  AngleAugmentation angle_step(const RcacAngleInput& in);

  /// Rate loops (u added to the rate-loop outputs, mixed with rcac_mix(alpha(axis), pid, u)).
  RateAugment rate_step(const RcacRateInput& in);

  /// Mixing weight of a rate axis' PID output: the configured alpha while that channel runs,
  /// else 1. Always 1 for the angle axes (no alpha there).
  float alpha(RcacAxis axis) const { return alpha_[index_of(axis)]; }

  /// Whether `axis` ran on its last tick.
  bool active(RcacAxis axis) const { return ch_[index_of(axis)].running(); }
  RcacLogRecord log(RcacAxis axis) const { return ch_[index_of(axis)].log(); }
  const RcacChannel<float>& channel(RcacAxis axis) const { return ch_[index_of(axis)]; }
  const RcacAttitudeConfig& config() const { return cfg_; }

 private:
  /// One channel's tick; the axis is a template argument so that its offsets are constants.
  template <RcacAxis kAxis>
  float step_axis(const RcacLoopInput& in, float dt, bool enabled);
  /// What follows from the configuration alone (the per-axis switches), set when it changes.
  void derive();

  RcacAttitudeConfig cfg_{};
  std::array<RcacChannel<float>, kRcacAxisCount> ch_{};
  std::array<bool, kRcacAxisCount> switched_on_{};  ///< master and channel switch both on
  std::array<float, kRcacAxisCount> alpha_{};       ///< alpha(axis) of the last tick
};

}  // namespace fc
