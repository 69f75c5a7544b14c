// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <bit>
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
/// Indices that stay failed across a change of state keep their stuck value.
///
/// Drawn ahead: the words an onset takes are the stream's next ones whenever they are drawn, so
/// apply() draws them before they are needed, on its calls without an onset, in two halves on two
/// calls (the word; then its Random positions for a surface and the throttle, the float
/// conversion), up to kAhead (8) words waiting. An onset takes the waiting words in order (then a
/// half-drawn one, then the stream itself, converting there as before, if more onsets come than
/// are waiting). The same words in the same order give the same stuck values; the onset's tick is
/// left with copies (the draw and the conversion were its worst cost). restart() and configure()
/// drop the waiting words with the stream. The decisions are integer only (the Cortex-M3 proof
/// covers this file, and apply() inside FailureSystem::inject); the two float steps, the
/// Q31-to-command conversion and the LOE multiply, are in failure_effect_output.cpp, a float file.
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
    ahead_count_ = 0;
    half_drawn_ = false;
  }

  /// Always inline (the failure system's inject() and inject_channels() call it every tick; GCC's
  /// -O2 kept it a call): the onsets and the draws ahead are out of line.
  [[gnu::always_inline]] inline ActuatorCommands apply(const ActuatorCommands& commanded,
                                                       std::uint8_t mask);

  /// Stuck values; meaningful for the indices in mask() with a stuck effect (all but Loe; for Loe
  /// it is the command at onset).
  const ActuatorCommands& held() const { return held_; }
  /// The word drawn from the effect stream at each index's last onset.
  const std::array<std::uint32_t, kActuatorCount>& drawn() const { return drawn_; }
  std::uint8_t mask() const { return mask_; }
  FailureEffect effect(Actuator a) const { return effect_[index_of(a)]; }

 private:
  /// A word of the effect stream drawn ahead, with the Random position it gives a surface and
  /// the throttle (the two float conversions, done when it is drawn).
  struct Draw {
    std::uint32_t u = 0;
    float surface = 0.0F;
    float throttle = 0.0F;
  };
  /// Words drawn ahead at most: a power of two (the ring's index wraps with a mask), above
  /// kActuatorCount (every index's onset on one tick).
  static constexpr unsigned kAhead = 8;
  static constexpr unsigned kAheadIndex = kAhead - 1U;
  static_assert((kAhead & kAheadIndex) == 0U && kAhead >= kActuatorCount);

  /// The onsets' draws and stuck values (the rare part of apply()).
  void capture(const ActuatorCommands& commanded, unsigned onset);
  /// capture() of one onset, index `i`, with a word waiting (the usual onset): inline.
  [[gnu::always_inline]] void take_waiting(const ActuatorCommands& commanded, std::size_t i) {
    const Draw& d = ahead_[ahead_head_];
    ahead_head_ = (ahead_head_ + 1U) & kAheadIndex;
    --ahead_count_;
    drawn_[i] = d.u;
    held_.value[i] = held_value(i, d.u, &d, commanded);
  }
  /// The stuck value of index `i` at its onset with word `u` (`ahead`: its positions, if drawn
  /// ahead).
  [[gnu::always_inline]] inline float held_value(std::size_t i, std::uint32_t u, const Draw* ahead,
                                                 const ActuatorCommands& commanded) const;
  /// Half of the next word drawn ahead: the word, or its positions (the caller checked there is
  /// room).
  void draw_ahead();

  std::array<FailureEffect, kActuatorCount> effect_{};  // all Hold
  std::array<float, kActuatorCount> value_{};
  float loe_k_ = 0.0F;
  std::uint32_t stuck_frac_q16_ = kQ16One;
  Xoshiro128ss seeded_{};  ///< the effect stream right after seeding
  Xoshiro128ss rng_{};
  ActuatorCommands held_{};
  std::array<std::uint32_t, kActuatorCount> drawn_{};
  /// The words drawn ahead, the next one at ahead_[ahead_head_] (a ring of ahead_count_).
  std::array<Draw, kAhead> ahead_{};
  unsigned ahead_head_ = 0;
  unsigned ahead_count_ = 0;
  bool half_drawn_ = false;  ///< the slot after the waiting words has its u, not its positions
  std::uint8_t mask_ = 0;
  std::uint8_t loe_mask_ = 0;  ///< bit i: effect_[i] is Loe (from configure)
};

/// Q31 stuck fraction of half travel for a drawn word (integer only; see FailureInjector).
constexpr std::int32_t stuck_q31(std::uint32_t u, std::uint32_t frac_q16) {
  const auto s = static_cast<std::int32_t>(u);  // two's complement (C++20): [-2^31, 2^31)
  return static_cast<std::int32_t>((static_cast<std::int64_t>(s) * frac_q16) >> 16U);
}

/// The Random stuck commands of one Q31 fraction: a surface's and the throttle's.
struct StuckPositions {
  float surface = 0.0F;
  float throttle = 0.0F;
};

// failure_effect_output.cpp (float):
/// Stuck command of index `i` for a Q31 fraction of half travel.
float stuck_position(std::size_t i, std::int32_t q31);
/// A surface's and the throttle's stuck command at once (stuck_position() picks one of them).
StuckPositions stuck_positions(std::int32_t q31);
/// Loss of effectiveness: k * command.
float loe_output(float commanded, float k);

float FailureInjector::held_value(std::size_t i, std::uint32_t u, const Draw* ahead,
                                  const ActuatorCommands& commanded) const {
  constexpr std::size_t kThrottle = index_of(Actuator::Thr);  // throttle channel too
  switch (effect_[i]) {
    case FailureEffect::Hold:
    case FailureEffect::Loe:
      return commanded.value[i];
    case FailureEffect::Zero:
      return 0.0F;
    case FailureEffect::Value:
      return value_[i];
    case FailureEffect::HardOver:
      return (u >> 31U) == 0U ? 1.0F : (i == kThrottle ? 0.0F : -1.0F);
    case FailureEffect::Random:
      if (ahead != nullptr) return i == kThrottle ? ahead->throttle : ahead->surface;
      return stuck_position(i, stuck_q31(u, stuck_frac_q16_));
  }
  return commanded.value[i];  // not reached: every effect is a case
}

ActuatorCommands FailureInjector::apply(const ActuatorCommands& commanded, std::uint8_t mask) {
  constexpr unsigned kAllActuators = (1U << kActuatorCount) - 1U;
  const unsigned failed = mask & kAllActuators;
  const unsigned onset = failed & ~unsigned{mask_};
  mask_ = mask;
  // One object returned on every path: built in the caller's result (no copy out of a local).
  ActuatorCommands out = commanded;
  if (onset == 0U) {
    // No onset: half a word drawn ahead if there is room (after a restart or an onset took some).
    if (ahead_count_ < kAhead) draw_ahead();
    if (failed == 0U) return out;  // nothing failed: the copy
  } else if ((onset & (onset - 1U)) == 0U && ahead_count_ != 0U) {
    // Onsets first (the stuck values they fix are output below in the same tick): one index
    // with a word waiting inline, any other case in capture().
    take_waiting(commanded, static_cast<std::size_t>(std::countr_zero(onset)));
  } else {
    capture(commanded, onset);
  }
  // A stuck index outputs its held value (a float copy); then a loss of effectiveness scales
  // its command. Unrolled (the budget image's -O2 does not unroll): a test and a conditional
  // copy an index, no loop over the set bits.
  const unsigned stuck = failed & ~unsigned{loe_mask_};
  const auto output_held = [&](std::size_t i) {
    if (((stuck >> i) & 1U) != 0U) out.value[i] = held_.value[i];
  };
  static_assert(kActuatorCount == 5, "one output_held per actuator");
  output_held(0);
  output_held(1);
  output_held(2);
  output_held(3);
  output_held(4);
  for (unsigned rest = failed & loe_mask_; rest != 0U; rest &= rest - 1U) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
    out.value[i] = loe_output(commanded.value[i], loe_k_);
  }
  return out;
}

}  // namespace fc
