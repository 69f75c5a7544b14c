// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_effect.hpp"
#include "shared/failure/xoshiro128ss.hpp"

namespace fc {

/// Q16 fixed point 1.0: FW_AF_STUCK_FRAC arrives as round(frac * 2^16).
inline constexpr std::uint32_t kQ16One = 1U << 16U;
/// The injector's effect stream: SplitMix64 stream 1 of FW_AF_SEED (the chain's states use 0).
inline constexpr std::uint32_t kEffectStream = 1;

/// Applies a failure mask to five commands: the physical actuators after the mixer, or, with the
/// channel injection point, the control channels roll, pitch, yaw, throttle, flaps before it (index
/// 3 is the throttle in both, travel [0, 1]; the others travel [-1, 1]).
///
/// At onset (the tick a bit turns on) the injector draws one 32-bit word u from its effect stream
/// for each newly failed index, in index order, whatever that index's effect (so an actuator's
/// draw does not depend on the others' effects), and fixes the stuck value:
///   Hold: the command at onset. Zero: 0 (neutral; THR 0 = motor off). Value: FW_AF_VAL_<ACT>.
///   HardOver: the upper travel limit if u < 2^31, else the lower one.
///   Random: q = (int32(u) * frac_q16) >> 16, a Q31 fraction of half travel; the position is
///     centre + half-travel * q * 2^-31 (surfaces 0 +/- 1, throttle 0.5 +/- 0.5).
///   Loe: no stuck value; every tick the output is FW_AF_LOE_K * command (toward neutral 0; for
///     the throttle a thrust loss).
/// Indices that stay failed across a change of state keep their stuck value. The decisions are
/// integer only (the Cortex-M3 proof covers this file); the two float steps, the Q31-to-command
/// conversion at onset and the LOE multiply, are in failure_effect_output.cpp, a float file.
class FailureInjector {
 public:
  /// `value` and `loe_k` must already be in range (the parameter bounds do it).
  void configure(const std::array<FailureEffect, kActuatorCount>& effect,
                 const std::array<float, kActuatorCount>& value, float loe_k = 0.0F,
                 std::uint32_t stuck_frac_q16 = kQ16One, std::uint32_t seed = 0);

  /// Restarts the effect stream from the seed (called at every switch-on, like the chain).
  void restart() {
    rng_ = seeded_;
    mask_ = 0;
  }

  ActuatorCommands apply(const ActuatorCommands& commanded, std::uint8_t mask);

  /// Stuck values; meaningful for the indices in mask() with a stuck effect (all but Loe; for Loe
  /// it is the command at onset).
  const ActuatorCommands& held() const { return held_; }
  /// The word drawn from the effect stream at each index's last onset.
  const std::array<std::uint32_t, kActuatorCount>& drawn() const { return drawn_; }
  std::uint8_t mask() const { return mask_; }
  FailureEffect effect(Actuator a) const { return effect_[index_of(a)]; }

 private:
  /// The onsets' draws and stuck values (the rare part of apply()).
  void capture(const ActuatorCommands& commanded, unsigned onset);

  std::array<FailureEffect, kActuatorCount> effect_{};  // all Hold
  std::array<float, kActuatorCount> value_{};
  float loe_k_ = 0.0F;
  std::uint32_t stuck_frac_q16_ = kQ16One;
  Xoshiro128ss seeded_{};  ///< the effect stream right after seeding
  Xoshiro128ss rng_{};
  ActuatorCommands held_{};
  std::array<std::uint32_t, kActuatorCount> drawn_{};
  std::uint8_t mask_ = 0;
  std::uint8_t loe_mask_ = 0;  ///< bit i: effect_[i] is Loe (from configure)
};

/// Q31 stuck fraction of half travel for a drawn word (integer only; see FailureInjector).
constexpr std::int32_t stuck_q31(std::uint32_t u, std::uint32_t frac_q16) {
  const auto s = static_cast<std::int32_t>(u);  // two's complement (C++20): [-2^31, 2^31)
  return static_cast<std::int32_t>((static_cast<std::int64_t>(s) * frac_q16) >> 16U);
}

// failure_effect_output.cpp (float):
/// Stuck command of index `i` for a Q31 fraction of half travel.
float stuck_position(std::size_t i, std::int32_t q31);
/// Loss of effectiveness: k * command.
float loe_output(float commanded, float k);

}  // namespace fc
