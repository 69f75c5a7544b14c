// SPDX-License-Identifier: MIT
#include "shared/failure/failure_system.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <vector>

#include "shared/failure/failure_golden.hpp"

namespace {

using fc::ActuatorCommands;
using fc::ChainEventKind;
using fc::FailureConfig;
using fc::FailureSystem;

constexpr ActuatorCommands kCmd{{0.1F, -0.2F, 0.3F, 0.6F, -0.5F}};
constexpr ActuatorCommands kCmd2{{-0.4F, 0.4F, -0.3F, 0.9F, 0.2F}};

std::array<std::uint16_t, 8> rc(std::uint16_t ch8) {
  return {1500, 1500, 1000, 1500, 1000, 1000, 1000, ch8};
}

TEST(FailureSystem, DefaultConstructedHasTheDefaultTableAndPassesThrough) {
  FailureSystem sys;
  EXPECT_EQ(sys.table().size(), 18U);
  EXPECT_EQ(sys.tick(0, rc(1000), kCmd).value, kCmd.value);
  EXPECT_EQ(sys.mask(), 0U);
}

TEST(FailureSystem, RcChannelEightAboveThresholdTurnsTheChainOn) {
  FailureSystem sys;
  ASSERT_TRUE(sys.configure(FailureConfig{}).ok());
  EXPECT_EQ(sys.table().size(), 18U);
  (void)sys.tick(0, rc(1500), kCmd);  // exactly the threshold: off
  EXPECT_FALSE(sys.event().has_value());
  (void)sys.tick(4000, rc(1501), kCmd);
  ASSERT_TRUE(sys.event().has_value());
  EXPECT_EQ(sys.event()->transition.kind, ChainEventKind::SwitchOn);
  // Channel absent (frame with 7 channels) or pulse 0 (RC lost): off.
  const std::array<std::uint16_t, 7> short_frame{2000, 2000, 2000, 2000, 2000, 2000, 2000};
  (void)sys.tick(8000, short_frame, kCmd);
  ASSERT_TRUE(sys.event().has_value());
  EXPECT_EQ(sys.event()->transition.kind, ChainEventKind::SwitchOff);
}

TEST(FailureSystem, SwitchOffMidFailureRestoresPassThroughInTheSameTick) {
  FailureSystem sys;
  FailureConfig cfg;
  cfg.seed = 42;
  ASSERT_TRUE(sys.configure(cfg).ok());
  std::uint64_t now = 0;
  (void)sys.tick(now, rc(2000), kCmd);
  // Fly until something is failed.
  ActuatorCommands out{};
  for (int i = 0; i < 250 * 60 && sys.mask() == 0; ++i) {
    now += 4000;
    out = sys.tick(now, rc(2000), kCmd);
  }
  ASSERT_NE(sys.mask(), 0U) << "seed 42 fails something within a minute (see golden file)";
  ASSERT_TRUE(sys.event().has_value());
  const auto& e = *sys.event();
  EXPECT_EQ(e.transition.mask, sys.mask());
  for (std::size_t a = 0; a < 5; ++a) {
    if ((sys.mask() >> a) & 1U) {
      EXPECT_EQ(e.held.value[a], kCmd.value[a]) << "hold at onset";
    }
  }
  // The command changes; failed actuators stay where they were.
  now += 4000;
  out = sys.tick(now, rc(2000), kCmd2);
  for (std::size_t a = 0; a < 5; ++a) {
    const bool failed = (sys.mask() >> a) & 1U;
    EXPECT_EQ(out.value[a], failed ? kCmd.value[a] : kCmd2.value[a]);
  }
  // Off: this very tick is pass-through.
  now += 4000;
  out = sys.tick(now, rc(1000), kCmd2);
  EXPECT_EQ(out.value, kCmd2.value);
  EXPECT_EQ(sys.mask(), 0U);
  EXPECT_EQ(sys.state(), 0U);
  ASSERT_TRUE(sys.event().has_value());
  EXPECT_EQ(sys.event()->transition.kind, ChainEventKind::SwitchOff);
}

TEST(FailureSystem, DisabledIsAlwaysPassThrough) {
  FailureSystem sys;
  FailureConfig cfg;
  cfg.enabled = false;
  ASSERT_TRUE(sys.configure(cfg).ok());
  for (std::uint64_t now = 0; now < 30'000'000; now += 4000) {
    EXPECT_EQ(sys.tick_switch(now, true, kCmd).value, kCmd.value);
  }
  EXPECT_EQ(sys.counters().switch_ons, 0U);
}

TEST(FailureSystem, EveryControllerMeetsTheSameSequenceForTheSameSeed) {
  // Two systems, different commands and different switch-on times: same states at the same
  // times since switch-on.
  auto run = [](std::uint64_t t_on, const ActuatorCommands& cmd) {
    FailureSystem sys;
    FailureConfig cfg;
    cfg.seed = 2024;
    EXPECT_TRUE(sys.configure(cfg).ok());
    std::vector<std::pair<std::uint64_t, std::uint8_t>> seq;
    for (std::uint64_t now = 0; now <= t_on + 40'000'000; now += 4000) {
      (void)sys.tick_switch(now, now >= t_on, cmd);
      if (sys.event() && sys.event()->transition.kind == ChainEventKind::Step) {
        seq.emplace_back(sys.event()->transition.since_on_us, sys.event()->transition.to);
      }
    }
    return seq;
  };
  const auto a = run(8'000'000, kCmd);
  const auto b = run(13'004'000, kCmd2);
  ASSERT_EQ(a.size(), 40U);
  EXPECT_EQ(a, b);
}

TEST(FailureSystem, BadRulesAreRejectedAndTheOldConfigurationKept) {
  FailureSystem sys;
  ASSERT_TRUE(sys.configure(FailureConfig{}).ok());
  FailureConfig bad;
  bad.p_loop_ppm = 800'000;
  bad.p_ground_ppm = 300'000;
  EXPECT_EQ(sys.configure(bad).error, fc::FailureTableError::BadProbability);
  EXPECT_EQ(sys.config().p_loop_ppm, 300'000U);
  EXPECT_EQ(sys.table().size(), 18U);
}

}  // namespace

namespace {

TEST(FailureSystemGolden, EffectValuesForSeed42MatchTheHeaderAndTheStream) {
  static FailureSystem sys;
  std::array<fc::GoldenOnset, fc::kGoldenOnsets.size()> got{};
  ASSERT_EQ(fc::collect_golden_onsets(sys, got), got.size());
  // The stream by hand: one word per onset in actuator order, stream 1 of seed 42.
  fc::Xoshiro128ss stream;
  stream.reseed(fc::kGoldenSeed, fc::kEffectStream);
  int hard_plus = 0;
  int hard_minus = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const fc::GoldenOnset& g = got[k];
    EXPECT_EQ(g.step, fc::kGoldenOnsets[k].step) << k;
    EXPECT_EQ(g.actuator, fc::kGoldenOnsets[k].actuator) << k;
    EXPECT_EQ(g.bits, fc::kGoldenOnsets[k].bits)
        << k << ": {" << g.step << ", " << int(g.actuator) << ", 0x" << std::hex << g.bits << "}";
    // The golden states say which step failed what (step k -> kGoldenStates[k - 1]).
    const std::uint32_t u = stream.next();
    const float v = std::bit_cast<float>(g.bits);
    if (fc::kGoldenEffects[g.actuator] == fc::FailureEffect::HardOver) {
      EXPECT_EQ(v, u < 0x8000'0000U ? 1.0F : -1.0F) << k;
      (v > 0.0F ? hard_plus : hard_minus) += 1;
    } else {
      EXPECT_EQ(v, fc::stuck_position(g.actuator, fc::stuck_q31(u, fc::kGoldenStuckFracQ16)));
      if (g.actuator == fc::index_of(fc::Actuator::Thr)) {
        EXPECT_GE(v, 0.25F);
        EXPECT_LE(v, 0.75F);
      } else {
        EXPECT_LE(std::abs(v), 0.5F);
      }
    }
  }
  EXPECT_GT(hard_plus, 0) << "both signs appear";
  EXPECT_GT(hard_minus, 0);
}

}  // namespace

namespace {

TEST(FailureSystem, JointChainDrivesTheActuatorAndSensorInjectorsFromOneMask) {
  static FailureSystem sys;
  FailureConfig cfg;
  cfg.seed = fc::kGoldenSeed;
  cfg.effect.fill(fc::FailureEffect::Zero);
  ASSERT_TRUE(sys.configure(cfg).ok());
  static fc::JointFailureStorage storage;
  fc::SensorFailureConfig joint;
  joint.joint = true;
  ASSERT_TRUE(sys.configure_sensors(joint, storage).ok());
  ASSERT_TRUE(sys.joint());
  EXPECT_EQ(sys.joint_table().size(), 184U);
  std::size_t steps = 0;
  bool actuator_seen = false;
  bool sensor_seen = false;
  for (std::uint64_t now = 0; steps < fc::kGoldenJointStates.size(); now += 4000) {
    const ActuatorCommands out = sys.tick_switch(now, true, kCmd);
    const fc::ComponentMask m = sys.components();
    EXPECT_EQ(m, sys.joint_table().mask(sys.state()));
    EXPECT_EQ(sys.mask(), fc::actuators_of(m));
    EXPECT_EQ(sys.sensor_injector().mask(), fc::sensors_of(m));
    for (std::size_t a = 0; a < fc::kActuatorCount; ++a) {
      const bool failed = ((m >> a) & 1U) != 0U;
      EXPECT_EQ(out.value[a], failed ? 0.0F : kCmd.value[a]) << a;
    }
    if (!sys.event() || sys.event()->transition.kind != ChainEventKind::Step) continue;
    // The same sequence as the bare joint chain: the golden joint states, seed 42.
    EXPECT_EQ(sys.event()->transition.to, fc::kGoldenJointStates[steps]) << steps;
    EXPECT_EQ(sys.event()->components, m);
    EXPECT_EQ(sys.event()->transition.mask, fc::actuators_of(m));
    actuator_seen = actuator_seen || fc::actuators_of(m) != 0U;
    sensor_seen = sensor_seen || fc::sensors_of(m) != 0U;
    ++steps;
  }
  EXPECT_TRUE(actuator_seen);
  EXPECT_TRUE(sensor_seen);
  // Off: ground and pass-through at once, sensors included.
  const ActuatorCommands off = sys.tick_switch(1'000'000'000, false, kCmd);
  EXPECT_EQ(off.value, kCmd.value);
  EXPECT_EQ(sys.sensor_injector().mask(), 0U);
}

TEST(FailureSystem, JointOffKeepsTheActuatorChainAndBadSensorEffectsAreRefused) {
  static FailureSystem sys;
  FailureConfig cfg;
  cfg.seed = fc::kGoldenSeed;
  ASSERT_TRUE(sys.configure(cfg).ok());
  static fc::JointFailureStorage storage;
  ASSERT_TRUE(sys.configure_sensors(fc::SensorFailureConfig{}, storage).ok());
  EXPECT_FALSE(sys.joint());
  std::size_t steps = 0;
  for (std::uint64_t now = 0; steps < fc::kGoldenStates.size(); now += 4000) {
    (void)sys.tick_switch(now, true, kCmd);
    EXPECT_EQ(sys.components(), sys.mask());
    EXPECT_EQ(sys.sensor_injector().mask(), 0U);
    if (!sys.event() || sys.event()->transition.kind != ChainEventKind::Step) continue;
    EXPECT_EQ(sys.event()->transition.to, fc::kGoldenStates[steps]) << steps;
    EXPECT_EQ(sys.event()->components, sys.event()->transition.mask);
    ++steps;
  }
  fc::SensorFailureConfig bad;
  bad.joint = true;
  bad.injector.effect[fc::index_of(fc::Sensor::Gps)] = fc::SensorEffect::Stuck;
  EXPECT_EQ(sys.configure_sensors(bad, storage).error, fc::FailureTableError::BadSensorEffect);
  EXPECT_FALSE(sys.joint());
  fc::SensorFailureConfig big;
  big.joint = true;
  big.rules.max_order = 4;
  EXPECT_EQ(sys.configure_sensors(big, storage).error, fc::FailureTableError::TooManyStates);
  EXPECT_FALSE(sys.joint());
}

}  // namespace
