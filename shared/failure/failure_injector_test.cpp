// SPDX-License-Identifier: MIT
#include "shared/failure/failure_injector.hpp"

#include <gtest/gtest.h>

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
