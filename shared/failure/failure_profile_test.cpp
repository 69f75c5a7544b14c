// SPDX-License-Identifier: MIT
#include "shared/failure/failure_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_params.hpp"
#include "shared/failure/failure_system.hpp"
#include "shared/failure/sensor_failure_profile.hpp"

namespace {

fc::FailureConfig config_of(const fc::FailureProfile& p, std::uint32_t seed) {
  fc::ParamStore store(fc::kFailureParams);
  EXPECT_EQ(store.set_all(p.params).error, fc::ParamError::None) << p.name;
  EXPECT_EQ(store.set("FW_AF_SEED", static_cast<float>(seed)), fc::ParamError::None);
  const fc::FailureConfigResult r = fc::load_failure_config(store);
  EXPECT_TRUE(r.ok()) << p.name;
  return r.config;
}

/// The state of every chain step over 3 minutes at 250 Hz, switch on throughout.
std::vector<std::uint8_t> timeline(const fc::FailureConfig& c) {
  static fc::FailureSystem sys;
  (void)sys.configure(c);
  std::vector<std::uint8_t> states;
  constexpr fc::ActuatorCommands kCmd{{0.1F, -0.1F, 0.2F, 0.5F, 0.0F}};
  for (std::uint64_t t = 0; t < 180'000'000; t += 4000) {
    sys.decide_switch(t, true);
    (void)sys.inject_channels({0.1F, 0.2F, 0.0F, 0.5F});
    (void)sys.inject(kCmd);
    if (sys.event() && sys.event()->transition.kind == fc::ChainEventKind::Step) {
      states.push_back(sys.state());
    }
  }
  return states;
}

TEST(FailureProfile, RegistryHasTheNamedProfiles) {
  std::set<std::string> names;
  for (const fc::FailureProfile& p : fc::failure_profiles()) {
    EXPECT_TRUE(names.insert(std::string(p.name)).second) << "unique: " << p.name;
    EXPECT_FALSE(p.summary.empty());
    EXPECT_EQ(fc::find_failure_profile(p.name), &p);
  }
  for (const char* n : {"physical", "lock", "paper2023"}) EXPECT_TRUE(names.count(n)) << n;
  EXPECT_EQ(fc::find_failure_profile("nope"), nullptr);
}

TEST(FailureProfile, EveryValueIsAFailureParameterInRange) {
  const fc::ParamStore store(fc::kFailureParams);
  for (const fc::FailureProfile& p : fc::failure_profiles()) {
    std::set<std::string_view> seen;
    for (const fc::ParamAssignment& a : p.params) {
      EXPECT_EQ(store.check(a.name, a.value), fc::ParamError::None) << p.name << " " << a.name;
      EXPECT_TRUE(seen.insert(a.name).second) << p.name << ": " << a.name << " twice";
    }
    // Every profile names the same parameters: applying one after another leaves no trace.
    EXPECT_EQ(p.params.size(), fc::failure_profiles()[0].params.size()) << p.name;
  }
}

TEST(FailureProfile, TheDefaultsAreThePhysicalProfile) {
  const fc::ParamStore defaults(fc::kFailureParams);
  const fc::FailureProfile* p = fc::find_failure_profile("physical");
  ASSERT_NE(p, nullptr);
  for (const fc::ParamAssignment& a : p->params) {
    EXPECT_EQ(defaults.get(a.name), a.value) << a.name;
  }
}

TEST(FailureProfile, LockIsHoldEverywhereOnTheRulesTable) {
  const fc::FailureConfig c = config_of(*fc::find_failure_profile("lock"), 1);
  for (const fc::FailureEffect e : c.effect) EXPECT_EQ(e, fc::FailureEffect::Hold);
  EXPECT_EQ(c.table, fc::FailureTableKind::Rules);
  EXPECT_EQ(c.inject, fc::FailureInjectionPoint::Actuator);
  EXPECT_EQ(c.step_period_us, 1'000'000U);
}

TEST(FailureProfile, Paper2023IsTheModulesBrokenLinkOnTheChannels) {
  const fc::FailureConfig c = config_of(*fc::find_failure_profile("paper2023"), 1);
  for (const fc::FailureEffect e : c.effect) EXPECT_EQ(e, fc::FailureEffect::Zero);
  EXPECT_EQ(c.table, fc::FailureTableKind::Paper2023);
  EXPECT_EQ(c.inject, fc::FailureInjectionPoint::Channel);
  EXPECT_EQ(c.p_loop_ppm, 300'000U);
  EXPECT_EQ(c.p_ground_ppm, 400'000U);
  EXPECT_EQ(c.step_period_us, 1'000'000U);
  static fc::FailureSystem sys;
  EXPECT_EQ(sys.configure(c).error, fc::FailureTableError::Unreachable);
  EXPECT_EQ(sys.table().size(), 15U);
}

TEST(FailureProfile, SameStateTimelineWhateverTheEffects) {
  // The separate streams: for one seed, every profile on the rules table and every effect on
  // every actuator see the same states at the same steps.
  for (const std::uint32_t seed : {1U, 42U, 977U}) {
    const std::vector<std::uint8_t> ref =
        timeline(config_of(*fc::find_failure_profile("lock"), seed));
    ASSERT_EQ(ref.size(), 179U);  // steps at 1 .. 179 s
    // physical steps at its own rate: the same states step for step as lock at that rate.
    const fc::FailureConfig physical = config_of(*fc::find_failure_profile("physical"), seed);
    fc::FailureConfig lock_at_rate = config_of(*fc::find_failure_profile("lock"), seed);
    lock_at_rate.step_period_us = physical.step_period_us;
    EXPECT_EQ(timeline(physical), timeline(lock_at_rate)) << seed;
    const std::vector<std::uint8_t> slow = timeline(physical);
    EXPECT_TRUE(std::equal(slow.begin(), slow.end(), ref.begin())) << "a prefix of the 1 Hz run";
    for (const fc::FailureEffectDef& d : fc::kFailureEffectDefs) {
      fc::FailureConfig c = config_of(*fc::find_failure_profile("lock"), seed);
      c.effect.fill(d.effect);
      c.loe_k = 0.5F;
      c.stuck_frac_q16 = 40'000;
      EXPECT_EQ(timeline(c), ref) << seed << " " << d.name;
      c.inject = fc::FailureInjectionPoint::Channel;
      EXPECT_EQ(timeline(c), ref) << seed << " " << d.name << " on the channels";
    }
  }
}

TEST(FailureProfile, ChannelInjectionActsBeforeTheMixerOnlyAndFlapsDoNothing) {
  fc::FailureConfig c = config_of(*fc::find_failure_profile("paper2023"), 1);
  c.table = fc::FailureTableKind::Rules;  // find the masks below in a table with every single
  static fc::FailureSystem sys;
  (void)sys.configure(c);
  constexpr fc::ActuatorCommands kCmd{{0.1F, -0.1F, 0.2F, 0.5F, 0.3F}};
  constexpr fc::ControlDemand kDemand{0.4F, -0.3F, 0.2F, 0.7F};
  // Replay: AIL_L bit (roll) at 1 s, RUD bit (flaps) at 2 s, THR bit (throttle) at 3 s.
  const std::array<fc::FailureTimelineEntry, 3> tl{{{1'000'000, *sys.table().find(0b00001)},
                                                    {2'000'000, *sys.table().find(0b10000)},
                                                    {3'000'000, *sys.table().find(0b01000)}}};
  ASSERT_EQ(sys.set_replay(tl), fc::TimelineError::None);
  auto tick = [&](std::uint64_t t) {
    sys.decide_switch(t, true);
    const fc::ControlDemand d = sys.inject_channels(kDemand);
    EXPECT_EQ(sys.inject(kCmd).value, kCmd.value) << "the actuators pass through";
    return d;
  };
  (void)tick(0);
  fc::ControlDemand d = tick(1'000'000);
  EXPECT_EQ(d.roll, 0.0F) << "AIL_L's bit is the roll channel: broken link, 0";
  EXPECT_EQ(d.pitch, kDemand.pitch);
  EXPECT_EQ(d.throttle, kDemand.throttle);
  d = tick(2'000'000);
  EXPECT_EQ(d.roll, kDemand.roll);
  EXPECT_EQ(d.pitch, kDemand.pitch);
  EXPECT_EQ(d.yaw, kDemand.yaw);
  EXPECT_EQ(d.throttle, kDemand.throttle) << "RUD's bit is flaps: nothing on this airframe";
  d = tick(3'000'000);
  EXPECT_EQ(d.throttle, 0.0F) << "THR: throttle channel 0";
  EXPECT_EQ(d.roll, kDemand.roll);
  // The actuator point leaves the channels alone.
  c.inject = fc::FailureInjectionPoint::Actuator;
  (void)sys.configure(c);
  ASSERT_EQ(sys.set_replay(tl), fc::TimelineError::None);
  sys.decide_switch(0, true);
  (void)sys.inject(kCmd);
  sys.decide_switch(1'000'000, true);
  EXPECT_EQ(sys.inject_channels(kDemand).roll, kDemand.roll);
  EXPECT_EQ(sys.inject(kCmd)[fc::Actuator::AilL], 0.0F);
}

}  // namespace

// The sensor profiles take their magnitudes and modes from kSensorFailureParams' defaults; these
// are the values the profiles wrote out in full before, which they must keep (but the gyro's
// bias jump, 0.05 rad/s before: the default chosen from flights, failure_params.hpp).
TEST(SensorFailureProfile, ValuesAreTheOnesTheProfilesAlwaysHad) {
  const std::vector<std::pair<std::string, float>> joint{
      {"FW_AF_SNS_EN", 1.0F},     {"FW_AF_SNS_ORDER", 3.0F},  {"FW_AF_SNS_W", 1.0F},
      {"FW_AF_MODE_GPS", 0.0F},   {"FW_AF_MODE_ARSP", 0.0F},  {"FW_AF_MODE_BARO", 0.0F},
      {"FW_AF_MODE_GYRO", 1.0F},  {"FW_AF_MODE_ACC", 1.0F},   {"FW_AF_GPS_JUMP", 50.0F},
      {"FW_AF_ARSP_DRIFT", 0.5F}, {"FW_AF_BARO_DRIFT", 0.5F}, {"FW_AF_MAG_OFS", 0.3F},
      {"FW_AF_GYRO_BIAS", 0.02F}, {"FW_AF_ACC_BIAS", 0.5F}};
  std::vector<std::pair<std::string, float>> drift = joint;
  for (auto& [name, value] : drift) {
    if (name == "FW_AF_MODE_GPS" || name == "FW_AF_MODE_ARSP" || name == "FW_AF_MODE_BARO")
      value = 1.0F;
    if (name == "FW_AF_MODE_GYRO" || name == "FW_AF_MODE_ACC") value = 0.0F;
  }
  const auto values = [](std::string_view profile) {
    const fc::SensorFailureProfile* p = fc::find_sensor_failure_profile(profile);
    std::vector<std::pair<std::string, float>> out;
    if (p == nullptr) return out;
    for (const fc::ParamAssignment& a : p->params) out.emplace_back(std::string(a.name), a.value);
    return out;
  };
  EXPECT_EQ(values("joint"), joint);
  EXPECT_EQ(values("drift"), drift);
  EXPECT_EQ(fc::sensor_failure_profiles().size(), 2U);
}

// Every sensor profile names every sensor parameter once, in the table's order, and the table
// accepts it.
TEST(SensorFailureProfile, NamesEveryParameterOnceOverTheDefaults) {
  for (const fc::SensorFailureProfile& p : fc::sensor_failure_profiles()) {
    ASSERT_EQ(p.params.size(), fc::kSensorFailureParams.size()) << p.name;
    for (std::size_t i = 0; i < p.params.size(); ++i) {
      EXPECT_EQ(p.params[i].name, fc::kSensorFailureParams[i].name) << p.name;
    }
    fc::ParamStore store(fc::kSensorFailureParams);
    ASSERT_EQ(store.set_all(p.params).error, fc::ParamError::None) << p.name;
    EXPECT_EQ(store.get("FW_AF_SNS_EN"), 1.0F) << p.name;
  }
}
