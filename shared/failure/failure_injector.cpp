// SPDX-License-Identifier: MIT
// Integer decisions and float copies only (part of the Cortex-M3 no-float proof); the float steps
// are called in failure_effect_output.cpp.
#include "shared/failure/failure_injector.hpp"

#include <bit>

namespace fc {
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
  ahead_count_ = 0;  // the words drawn ahead were of the old seed's stream
  half_drawn_ = false;
  mask_ = 0;  // a new configuration starts from pass-through; failures capture again at onset
}

void FailureInjector::draw_ahead() {
  Draw& d = ahead_[(ahead_head_ + ahead_count_) & kAheadIndex];
  if (!half_drawn_) {
    d.u = rng_.next();
    half_drawn_ = true;
    return;
  }
  const StuckPositions p = stuck_positions(stuck_q31(d.u, stuck_frac_q16_));
  d.surface = p.surface;
  d.throttle = p.throttle;
  half_drawn_ = false;
  ++ahead_count_;
}

void FailureInjector::capture(const ActuatorCommands& commanded, unsigned onset) {
  // In index order (so the same draws as one pass over the failed indices): one word each from
  // the effect stream (the waiting words first, then a half-drawn one), and the stuck value fixed.
  for (unsigned rest = onset; rest != 0U; rest &= rest - 1U) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
    if (ahead_count_ != 0U) {
      take_waiting(commanded, i);  // a word with its positions
      continue;
    }
    std::uint32_t u = 0;
    if (half_drawn_) {
      u = ahead_[ahead_head_].u;  // the tail is the head with no word waiting
      half_drawn_ = false;
    } else {
      u = rng_.next();
    }
    drawn_[i] = u;
    held_.value[i] = held_value(i, u, nullptr, commanded);
  }
}

}  // namespace fc
