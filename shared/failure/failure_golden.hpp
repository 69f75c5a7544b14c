// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_system.hpp"

namespace fc {

/// The first 50 states (one per step) of the default chain (max order 3, p_loop 0.3, p_ground 0.4)
/// for FW_AF_SEED = 42: the same numbers as testdata/golden_seed42_default.csv (the host test
/// checks both agree), for target builds that must show they draw the same sequence.
inline constexpr std::uint32_t kGoldenSeed = 42;
inline constexpr std::array<std::uint8_t, 50> kGoldenStates{
    1,  10, 0, 2, 2,  2,  2, 2, 9, 9, 9, 0, 4,  4, 0, 1, 1, 0, 3, 0, 0, 0, 1, 10, 14,
    14, 12, 5, 5, 13, 16, 8, 4, 0, 0, 0, 3, 12, 0, 4, 4, 8, 0, 4, 4, 4, 0, 0, 0,  4,
};

/// The first 50 states of the joint chain (actuators and sensors, JointRules{}: order 3, at most 3
/// actuators, p_loop 0.3, p_ground 0.4, equal class weights; 184 states) for the same seed, as
/// testdata/golden_seed42_joint.csv.
inline constexpr std::array<std::uint8_t, 50> kGoldenJointStates{
    2,   55, 0,  4,  4,   4,   4,  4,  23, 23, 23, 0, 8,  8, 0, 2, 2,  0, 5, 0, 0, 0, 1, 54, 166,
    166, 59, 59, 59, 176, 176, 30, 30, 0,  0,  0,  6, 43, 0, 8, 8, 32, 0, 9, 9, 9, 0, 0, 0,  7};

}  // namespace fc

namespace fc {

/// The effect stream's golden values: the default chain for seed 42, with hard-over on AIL_L, ELE
/// and RUD and a random stuck position (within half travel) on AIL_R and THR. Each entry is one
/// onset: the chain step it happened at, the actuator, and the stuck command's IEEE-754 bits.
struct GoldenOnset {
  std::uint32_t step;
  std::uint8_t actuator;
  std::uint32_t bits;
};

inline constexpr std::array<FailureEffect, kActuatorCount> kGoldenEffects{
    FailureEffect::HardOver, FailureEffect::Random, FailureEffect::HardOver, FailureEffect::Random,
    FailureEffect::HardOver};
inline constexpr std::uint32_t kGoldenStuckFracQ16 = 1U << 15U;  // 0.5

inline constexpr std::array<GoldenOnset, 16> kGoldenOnsets{{
    {1, 0, 0xbf800000},
    {2, 4, 0xbf800000},
    {4, 1, 0xbd701090},
    {9, 3, 0x3f3da736},
    {13, 3, 0x3f2d5adc},
    {16, 0, 0xbf800000},
    {19, 2, 0x3f800000},
    {23, 0, 0xbf800000},
    {24, 4, 0xbf800000},
    {25, 2, 0xbf800000},
    {30, 3, 0x3ef57023},
    {31, 0, 0x3f800000},
    {37, 2, 0x3f800000},
    {38, 4, 0xbf800000},
    {40, 3, 0x3f105eca},
    {42, 0, 0x3f800000},
}};

/// Drives `sys` (configured with the golden effects) at 250 Hz with the switch on from 5 s and
/// records the first onsets; returns how many it found within 100 s.
inline std::size_t collect_golden_onsets(FailureSystem& sys,
                                         std::array<GoldenOnset, kGoldenOnsets.size()>& out) {
  FailureConfig c{};
  c.seed = kGoldenSeed;
  c.effect = kGoldenEffects;
  c.stuck_frac_q16 = kGoldenStuckFracQ16;
  (void)sys.configure(c);
  constexpr ActuatorCommands kCmd{{0.1F, -0.2F, 0.3F, 0.6F, -0.5F}};
  std::size_t n = 0;
  std::uint8_t before = 0;
  std::uint32_t step = 0;
  for (std::uint64_t now = 0; n < out.size() && now < 100'000'000ULL; now += 4000) {
    sys.decide_switch(now, now >= 5'000'000ULL);
    const ActuatorCommands o = sys.inject(kCmd);
    if (sys.event() && sys.event()->transition.kind == ChainEventKind::Step) {
      step = sys.event()->transition.step;
    }
    const auto onset = static_cast<std::uint8_t>(sys.mask() & ~before);
    before = sys.mask();
    for (std::uint8_t a = 0; a < kActuatorCount && n < out.size(); ++a) {
      if ((onset >> a) & 1U) out[n++] = {step, a, std::bit_cast<std::uint32_t>(o.value[a])};
    }
  }
  return n;
}

}  // namespace fc
