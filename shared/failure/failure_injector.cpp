// SPDX-License-Identifier: MIT
// Integer decisions and float copies only (part of the Cortex-M3 no-float proof); the float steps
// are called in failure_effect_output.cpp.
#include "shared/failure/failure_injector.hpp"

#include <bit>

namespace fc {
namespace {

constexpr std::size_t kThrottle = index_of(Actuator::Thr);  // throttle channel too
constexpr unsigned kAllActuators = (1U << kActuatorCount) - 1U;

}  // namespace

void FailureInjector::configure(const std::array<FailureEffect, kActuatorCount>& effect,
                                const std::array<float, kActuatorCount>& value, float loe_k,
                                std::uint32_t stuck_frac_q16, std::uint32_t seed) {
  effect_ = effect;
  loe_mask_ = 0;
  for (std::size_t i = 0; i < kActuatorCount; ++i) {
    if (effect[i] == FailureEffect::Loe)
      loe_mask_ = static_cast<std::uint8_t>(loe_mask_ | (1U << i));
  }
  value_ = value;
  loe_k_ = loe_k;
  stuck_frac_q16_ = stuck_frac_q16 > kQ16One ? kQ16One : stuck_frac_q16;
  seeded_.reseed(seed, kEffectStream);
  rng_ = seeded_;
  mask_ = 0;  // a new configuration starts from pass-through; failures capture again at onset
}

void FailureInjector::capture(const ActuatorCommands& commanded, unsigned onset) {
  // In index order (so the same draws as one pass over the failed indices): one word each from
  // the effect stream, and the stuck value fixed.
  for (unsigned rest = onset; rest != 0U; rest &= rest - 1U) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
    const std::uint32_t u = rng_.next();
    drawn_[i] = u;
    switch (effect_[i]) {
      case FailureEffect::Hold:
      case FailureEffect::Loe:
        held_.value[i] = commanded.value[i];
        break;
      case FailureEffect::Zero:
        held_.value[i] = 0.0F;
        break;
      case FailureEffect::Value:
        held_.value[i] = value_[i];
        break;
      case FailureEffect::HardOver:
        held_.value[i] = (u >> 31U) == 0U ? 1.0F : (i == kThrottle ? 0.0F : -1.0F);
        break;
      case FailureEffect::Random:
        held_.value[i] = stuck_position(i, stuck_q31(u, stuck_frac_q16_));
        break;
    }
  }
}

ActuatorCommands FailureInjector::apply(const ActuatorCommands& commanded, std::uint8_t mask) {
  const unsigned failed = mask & kAllActuators;
  const unsigned onset = failed & ~unsigned{mask_};
  mask_ = mask;
  // One object returned on every path: built in the caller's result (no copy out of a local).
  ActuatorCommands out = commanded;
  if (failed == 0U) return out;  // nothing failed: the copy
  // Onsets first (the stuck values they fix are output below in the same tick).
  if (onset != 0U) capture(commanded, onset);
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
