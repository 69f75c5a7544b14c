// SPDX-License-Identifier: MIT
#include "shared/failure/failure_injector.hpp"
#include "shared/failure/failure_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cstdint>

namespace {

using fc::Actuator;
using fc::ActuatorCommands;
using fc::FailureEffect;
using fc::FailureInjector;

constexpr ActuatorCommands kA{{0.1F, -0.2F, 0.3F, 0.6F, -0.5F}};
constexpr ActuatorCommands kB{{-0.7F, 0.8F, -0.9F, 0.2F, 0.4F}};

TEST(FailureInjector, NoMaskIsPassThrough) {
  FailureInjector inj;
  EXPECT_EQ(inj.apply(kA, 0).value, kA.value);
  EXPECT_EQ(inj.apply(kB, 0).value, kB.value);
}

TEST(FailureInjector, HoldZeroAndValueOnEachActuator) {
  const std::array<float, 5> values{0.25F, -0.25F, 0.5F, 0.75F, -0.75F};
  for (std::size_t a = 0; a < fc::kActuatorCount; ++a) {
    const auto bit = static_cast<std::uint8_t>(1U << a);
    for (FailureEffect e : {FailureEffect::Hold, FailureEffect::Zero, FailureEffect::Value}) {
      std::array<FailureEffect, 5> effects{};
      effects[a] = e;
      FailureInjector inj;
      inj.configure(effects, values);
      (void)inj.apply(kA, 0);
      const ActuatorCommands onset = inj.apply(kA, bit);  // fails now, while commanded kA
      const ActuatorCommands later = inj.apply(kB, bit);  // the command moves on
      const float stuck = e == FailureEffect::Hold   ? kA.value[a]
                          : e == FailureEffect::Zero ? 0.0F
                                                     : values[a];
      EXPECT_EQ(onset.value[a], stuck) << fc::kActuatorNames[a] << " " << fc::to_string(e);
      EXPECT_EQ(later.value[a], stuck) << fc::kActuatorNames[a] << " " << fc::to_string(e);
      EXPECT_EQ(inj.held().value[a], stuck);
      for (std::size_t o = 0; o < fc::kActuatorCount; ++o) {
        if (o != a) {
          EXPECT_EQ(later.value[o], kB.value[o]) << "others pass through";
        }
      }
      // Released: pass-through at once.
      EXPECT_EQ(inj.apply(kB, 0).value, kB.value);
    }
  }
}

TEST(FailureInjector, StaysStuckAcrossStateChangesAndRecapturesAfterRelease) {
  FailureInjector inj;
  const auto ail_l = fc::bit_of(Actuator::AilL);
  const auto ele = fc::bit_of(Actuator::Ele);
  (void)inj.apply(kA, ail_l);                                // AIL_L stuck at 0.1
  const ActuatorCommands both = inj.apply(kB, ail_l | ele);  // ELE joins, stuck at -0.9
  EXPECT_EQ(both[Actuator::AilL], kA[Actuator::AilL]);
  EXPECT_EQ(both[Actuator::Ele], kB[Actuator::Ele]);
  const ActuatorCommands ele_only = inj.apply(kA, ele);     // AIL_L released
  EXPECT_EQ(ele_only[Actuator::AilL], kA[Actuator::AilL]);  // its live command
  EXPECT_EQ(ele_only[Actuator::Ele], kB[Actuator::Ele]);    // still stuck
  (void)inj.apply(kB, ele);
  const ActuatorCommands again = inj.apply(kB, ail_l | ele);  // AIL_L fails again, now at -0.7
  EXPECT_EQ(again[Actuator::AilL], kB[Actuator::AilL]);
  EXPECT_EQ(inj.mask(), ail_l | ele);
}

}  // namespace

namespace {

constexpr std::array<float, 5> kNoValues{};

std::array<FailureEffect, 5> all(FailureEffect e) {
  return {e, e, e, e, e};
}

/// The effect stream as the injector must draw it: stream 1 of the seed.
fc::Xoshiro128ss effect_stream(std::uint32_t seed) {
  fc::Xoshiro128ss r;
  r.reseed(seed, fc::kEffectStream);
  return r;
}

TEST(FailureInjectorEffects, EffectCountFollowsTheEnum) {
  EXPECT_EQ(fc::kFailureEffectCount, 6U);
  EXPECT_EQ(fc::to_string(FailureEffect::HardOver), "hardover");
  EXPECT_EQ(fc::to_string(FailureEffect::Loe), "loe");
  EXPECT_EQ(static_cast<int>(FailureEffect::Value), 2) << "0..2 keep their numbers";
}

TEST(FailureInjectorEffects, EffectStreamDiffersFromStateStream) {
  fc::Xoshiro128ss state(7);
  fc::Xoshiro128ss effect = effect_stream(7);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += state.next() == effect.next() ? 1 : 0;
  EXPECT_EQ(same, 0);
}

TEST(FailureInjectorEffects, HardOverSignFromTheStreamAtOnsetHeldThenReleased) {
  constexpr std::uint32_t kSeed = 42;
  FailureInjector inj;
  inj.configure(all(FailureEffect::HardOver), kNoValues, 0.0F, fc::kQ16One, kSeed);
  fc::Xoshiro128ss ref = effect_stream(kSeed);
  int plus = 0;
  int minus = 0;
  for (int onset = 0; onset < 40; ++onset) {
    const std::uint8_t bit = static_cast<std::uint8_t>(1U << (onset % 5));
    const std::size_t a = static_cast<std::size_t>(onset % 5);
    (void)inj.apply(kA, 0);
    const std::uint32_t u = ref.next();
    const bool up = u < 0x8000'0000U;
    const float expected = up ? 1.0F : (a == 3 ? 0.0F : -1.0F);  // THR travels [0, 1]
    const ActuatorCommands at = inj.apply(kA, bit);
    EXPECT_EQ(at.value[a], expected) << "onset " << onset;
    EXPECT_EQ(inj.drawn()[a], u);
    EXPECT_EQ(inj.apply(kB, bit).value[a], expected) << "held while the command moves";
    EXPECT_EQ(inj.apply(kB, 0).value[a], kB.value[a]) << "released on return to ground";
    (up ? plus : minus) += 1;
  }
  EXPECT_GT(plus, 5);
  EXPECT_GT(minus, 5);
}

TEST(FailureInjectorEffects, RandomStuckUniformWithinTheFractionOfTravel) {
  constexpr std::uint32_t kSeed = 3;
  constexpr float kFrac = 0.5F;
  constexpr std::uint32_t kFracQ16 = 32768;
  FailureInjector inj;
  inj.configure(all(FailureEffect::Random), kNoValues, 0.0F, kFracQ16, kSeed);
  fc::Xoshiro128ss ref = effect_stream(kSeed);
  float lo = 1.0F;
  float hi = -1.0F;
  for (int onset = 0; onset < 200; ++onset) {
    (void)inj.apply(kA, 0);
    const ActuatorCommands at = inj.apply(kA, fc::bit_of(Actuator::AilL));
    const std::uint32_t u = ref.next();
    // By hand: int32(u) / 2^31 * 0.5.
    const double expected = static_cast<double>(static_cast<std::int32_t>(u)) / 2147483648.0 * 0.5;
    EXPECT_NEAR(at[Actuator::AilL], expected, 1e-7);
    EXPECT_EQ(inj.apply(kB, fc::bit_of(Actuator::AilL))[Actuator::AilL], at[Actuator::AilL]);
    EXPECT_EQ(inj.apply(kB, 0)[Actuator::AilL], kB[Actuator::AilL]) << "released at ground";
    lo = std::min(lo, at[Actuator::AilL]);
    hi = std::max(hi, at[Actuator::AilL]);
  }
  EXPECT_GE(lo, -kFrac);
  EXPECT_LT(hi, kFrac);
  EXPECT_LT(lo, -0.45F) << "uniform: 200 draws reach near both ends";
  EXPECT_GT(hi, 0.45F);
}

TEST(FailureInjectorEffects, RandomStuckThrottleAboutMidTravel) {
  FailureInjector inj;
  inj.configure(all(FailureEffect::Random), kNoValues, 0.0F, fc::kQ16One, 9);
  for (int onset = 0; onset < 100; ++onset) {
    (void)inj.apply(kA, 0);
    const float thr = inj.apply(kA, fc::bit_of(Actuator::Thr))[Actuator::Thr];
    EXPECT_GE(thr, 0.0F);
    EXPECT_LE(thr, 1.0F);
  }
  EXPECT_EQ(fc::stuck_position(3, 0), 0.5F);
  EXPECT_EQ(fc::stuck_position(3, INT32_MIN), 0.0F);
  EXPECT_EQ(fc::stuck_position(0, INT32_MIN), -1.0F);
  EXPECT_EQ(fc::stuck_q31(0x8000'0000U, fc::kQ16One), INT32_MIN);
  EXPECT_EQ(fc::stuck_q31(0x4000'0000U, 32768), 0x2000'0000);
}

TEST(FailureInjectorEffects, LossOfEffectivenessScalesEveryTickAndReleases) {
  for (const float k : {0.0F, 0.25F, 1.0F}) {
    FailureInjector inj;
    inj.configure(all(FailureEffect::Loe), kNoValues, k, fc::kQ16One, 1);
    (void)inj.apply(kA, 0);
    const ActuatorCommands a = inj.apply(kA, fc::kAllActuatorsMask);
    const ActuatorCommands b = inj.apply(kB, fc::kAllActuatorsMask);
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(a.value[i], k * kA.value[i]) << "k " << k;
      EXPECT_EQ(b.value[i], k * kB.value[i]) << "follows the command, scaled";
    }
    if (k == 1.0F) {
      EXPECT_EQ(b.value, kB.value) << "k = 1: no loss";
    }
    if (k == 0.0F) {
      EXPECT_EQ(b.value, (std::array<float, 5>{})) << "k = 0: nothing left";
    }
    EXPECT_EQ(inj.apply(kB, 0).value, kB.value);
  }
  // In between, by hand: THR 0.6 at k 0.25 gives 0.15 thrust command.
  EXPECT_FLOAT_EQ(fc::loe_output(0.6F, 0.25F), 0.15F);
}

TEST(FailureInjectorEffects, DrawsDoNotDependOnOtherActuatorsEffects) {
  // AIL_L hard-over; the others change effect: AIL_L meets the same words.
  std::array<FailureEffect, 5> e1 = all(FailureEffect::Hold);
  std::array<FailureEffect, 5> e2 = all(FailureEffect::Random);
  e1[0] = e2[0] = FailureEffect::HardOver;
  FailureInjector i1;
  FailureInjector i2;
  i1.configure(e1, kNoValues, 0.0F, fc::kQ16One, 5);
  i2.configure(e2, kNoValues, 0.0F, fc::kQ16One, 5);
  for (int k = 0; k < 30; ++k) {
    const auto m = static_cast<std::uint8_t>(k % 2 == 0 ? 0 : (k % 3 == 0 ? 0b11101 : 0b00101));
    EXPECT_EQ(i1.apply(kA, m)[Actuator::AilL], i2.apply(kA, m)[Actuator::AilL]);
    EXPECT_EQ(i1.drawn(), i2.drawn());
  }
}

TEST(FailureInjectorEffects, RestartReplaysTheSameStuckValues) {
  FailureInjector inj;
  inj.configure(all(FailureEffect::Random), kNoValues, 0.0F, fc::kQ16One, 11);
  std::array<float, 8> first{};
  for (float& v : first) {
    (void)inj.apply(kA, 0);
    v = inj.apply(kA, 1)[Actuator::AilL];
  }
  inj.restart();
  for (const float v : first) {
    (void)inj.apply(kB, 0);
    EXPECT_EQ(inj.apply(kB, 1)[Actuator::AilL], v);
  }
}

TEST(FailureInjectorEffects, WordsDrawnAheadAreTheStreamInOrder) {
  // Onsets after 0, 1, 2, ... calls without one (so none, half a word, or several words drawn
  // ahead), one or several indices at once, a restart midway: every onset takes the effect
  // stream's next word in index order and the stuck value it gives, as without drawing ahead.
  constexpr std::uint32_t kSeed = 21;
  constexpr std::uint32_t kFracQ16 = 40000;
  const std::array<FailureEffect, 5> effects{FailureEffect::Random, FailureEffect::HardOver,
                                             FailureEffect::Random, FailureEffect::Random,
                                             FailureEffect::Hold};
  FailureInjector inj;
  inj.configure(effects, kNoValues, 0.0F, kFracQ16, kSeed);
  fc::Xoshiro128ss ref = effect_stream(kSeed);
  std::uint8_t mask = 0;
  int onsets = 0;
  for (int k = 0; k < 400; ++k) {
    if (k == 200) {
      inj.restart();
      ref = effect_stream(kSeed);
      mask = 0;
    }
    // A new mask after k % 7 quiet calls; masks with one, two and three new indices.
    for (int q = 0; q < k % 7; ++q) (void)inj.apply(kB, mask);
    const auto next = static_cast<std::uint8_t>((k * 11 + 3) % 32);
    const ActuatorCommands out = inj.apply(kA, next);
    for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
      const bool onset = ((next & ~mask) >> i & 1U) != 0U;
      if (!onset) continue;
      ++onsets;
      const std::uint32_t u = ref.next();
      EXPECT_EQ(inj.drawn()[i], u) << "call " << k << " index " << i;
      float stuck = kA.value[i];
      if (effects[i] == FailureEffect::Random) {
        stuck = fc::stuck_position(i, fc::stuck_q31(u, kFracQ16));
      } else if (effects[i] == FailureEffect::HardOver) {
        stuck = u < 0x8000'0000U ? 1.0F : -1.0F;
      }
      EXPECT_EQ(out.value[i], stuck) << "call " << k << " index " << i;
    }
    mask = next;
  }
  EXPECT_GT(onsets, 400);
  // The two conversions of a word drawn ahead are stuck_position's, bit for bit.
  for (const std::int32_t q : {INT32_MIN, -12345678, 0, 1, 987654321, INT32_MAX}) {
    const fc::StuckPositions p = fc::stuck_positions(q);
    EXPECT_EQ(p.surface, fc::stuck_position(0, q));
    EXPECT_EQ(p.throttle, fc::stuck_position(3, q));
  }
}

}  // namespace
