// SPDX-License-Identifier: MIT
#include "shared/failure/sensor_failure_injector.hpp"

#include <gtest/gtest.h>

#include <array>

namespace {

using fc::Sensor;
using fc::SensorEffect;
using fc::SensorInjector;
using fc::SensorInjectorConfig;

constexpr std::uint8_t bit(Sensor s) {
  return static_cast<std::uint8_t>(1U << fc::index_of(s));
}
float sign_of(std::uint32_t u, unsigned axis) {
  return ((u >> (31U - axis)) & 1U) != 0U ? -1.0F : 1.0F;
}

SensorInjector make(const SensorInjectorConfig& c, std::uint32_t seed = 42) {
  SensorInjector inj;
  EXPECT_TRUE(inj.configure(c, seed));
  return inj;
}

TEST(SensorInjector, HealthySensorsPassThrough) {
  SensorInjector inj = make({});
  inj.update(1000, 0);
  std::array<float, 3> pos{1.0F, 2.0F, 3.0F};
  std::array<float, 3> g{0.1F, 0.2F, 0.3F};
  float tas = 17.0F;
  EXPECT_TRUE(inj.gps(pos));
  inj.gyro(g);
  inj.airspeed(tas);
  EXPECT_EQ(pos, (std::array<float, 3>{1.0F, 2.0F, 3.0F}));
  EXPECT_EQ(g, (std::array<float, 3>{0.1F, 0.2F, 0.3F}));
  EXPECT_EQ(tas, 17.0F);
}

TEST(SensorInjector, GpsLossDropsTheSamplesUntilRecovery) {
  SensorInjector inj = make({});  // GPS: loss (default)
  std::array<float, 3> pos{1.0F, 2.0F, 3.0F};
  inj.update(0, bit(Sensor::Gps));
  EXPECT_FALSE(inj.gps(pos));
  inj.update(4000, 0);
  EXPECT_TRUE(inj.gps(pos));
}

TEST(SensorInjector, GpsJumpStepsNorthAndEastWithDrawnSigns) {
  SensorInjectorConfig c{};
  c.effect[fc::index_of(Sensor::Gps)] = SensorEffect::Jump;
  c.magnitude[fc::index_of(Sensor::Gps)] = 50.0F;
  SensorInjector inj = make(c);
  inj.update(0, bit(Sensor::Gps));
  const std::uint32_t u = inj.drawn()[fc::index_of(Sensor::Gps)];
  for (int k = 0; k < 3; ++k) {  // the jump persists, the same on every sample
    std::array<float, 3> pos{100.0F, -20.0F, -50.0F};
    EXPECT_TRUE(inj.gps(pos));
    EXPECT_EQ(pos[0], 100.0F + 50.0F * sign_of(u, 0));
    EXPECT_EQ(pos[1], -20.0F + 50.0F * sign_of(u, 1));
    EXPECT_EQ(pos[2], -50.0F) << "height untouched";
  }
}

TEST(SensorInjector, StuckHoldsTheFirstSampleAfterOnsetAndRetakesAtTheNextOnset) {
  SensorInjector inj = make({});  // airspeed and baro: stuck (defaults)
  inj.update(0, bit(Sensor::Airspeed) | bit(Sensor::Baro));
  float tas = 18.0F;
  float alt = 100.0F;
  inj.airspeed(tas);
  inj.baro(alt);
  EXPECT_EQ(tas, 18.0F);
  for (float v : {10.0F, 25.0F}) {
    float t = v;
    float a = v * 10.0F;
    inj.airspeed(t);
    inj.baro(a);
    EXPECT_EQ(t, 18.0F);
    EXPECT_EQ(a, 100.0F);
  }
  inj.update(4000, 0);
  tas = 21.0F;
  inj.airspeed(tas);
  EXPECT_EQ(tas, 21.0F) << "released at recovery";
  inj.update(8000, bit(Sensor::Airspeed));
  inj.airspeed(tas);
  tas = 30.0F;
  inj.airspeed(tas);
  EXPECT_EQ(tas, 21.0F) << "a new onset takes a new value";
}

TEST(SensorInjector, DriftGrowsWithTimeSinceOnset) {
  SensorInjectorConfig c{};
  c.effect[fc::index_of(Sensor::Airspeed)] = SensorEffect::Drift;
  c.effect[fc::index_of(Sensor::Baro)] = SensorEffect::Drift;
  c.magnitude[fc::index_of(Sensor::Airspeed)] = 0.5F;
  c.magnitude[fc::index_of(Sensor::Baro)] = 2.0F;
  SensorInjector inj = make(c);
  const std::uint64_t t0 = 10'000'000;
  inj.update(t0, bit(Sensor::Airspeed) | bit(Sensor::Baro));
  const float sa = sign_of(inj.drawn()[fc::index_of(Sensor::Airspeed)], 0);
  const float sb = sign_of(inj.drawn()[fc::index_of(Sensor::Baro)], 0);
  float tas = 20.0F;
  inj.airspeed(tas);
  EXPECT_EQ(tas, 20.0F) << "no drift at onset";
  inj.update(t0 + 4'000'000, bit(Sensor::Airspeed) | bit(Sensor::Baro));
  tas = 20.0F;
  float alt = 100.0F;
  inj.airspeed(tas);
  inj.baro(alt);
  EXPECT_FLOAT_EQ(tas, 20.0F + sa * 2.0F);
  EXPECT_FLOAT_EQ(alt, 100.0F + sb * 8.0F);
}

TEST(SensorInjector, MagOffsetAndImuBiasJumpsAddADrawnSignPerAxis) {
  SensorInjectorConfig c{};
  c.magnitude[fc::index_of(Sensor::Mag)] = 0.3F;
  c.magnitude[fc::index_of(Sensor::Gyro)] = 0.05F;
  c.magnitude[fc::index_of(Sensor::Accel)] = 0.5F;
  SensorInjector inj = make(c);
  inj.update(0, bit(Sensor::Mag) | bit(Sensor::Gyro) | bit(Sensor::Accel));
  struct Case {
    Sensor s;
    float m;
  };
  for (const Case k :
       {Case{Sensor::Mag, 0.3F}, Case{Sensor::Gyro, 0.05F}, Case{Sensor::Accel, 0.5F}}) {
    std::array<float, 3> v{0.2F, -0.1F, 0.4F};
    const std::array<float, 3> before = v;
    if (k.s == Sensor::Mag) inj.mag(v);
    if (k.s == Sensor::Gyro) inj.gyro(v);
    if (k.s == Sensor::Accel) inj.accel(v);
    const std::uint32_t u = inj.drawn()[fc::index_of(k.s)];
    for (unsigned a = 0; a < 3; ++a) {
      EXPECT_EQ(v[a], before[a] + k.m * sign_of(u, a)) << fc::kSensorNames[fc::index_of(k.s)];
    }
  }
}

TEST(SensorInjector, StuckImuHoldsAllThreeAxes) {
  SensorInjectorConfig c{};
  c.effect[fc::index_of(Sensor::Gyro)] = SensorEffect::Stuck;
  c.effect[fc::index_of(Sensor::Accel)] = SensorEffect::Stuck;
  SensorInjector inj = make(c);
  inj.update(0, bit(Sensor::Gyro) | bit(Sensor::Accel));
  std::array<float, 3> g{0.1F, 0.2F, 0.3F};
  std::array<float, 3> a{0.0F, 0.0F, -9.8F};
  inj.gyro(g);
  inj.accel(a);
  g = {1.0F, 1.0F, 1.0F};
  a = {2.0F, 2.0F, 2.0F};
  inj.gyro(g);
  inj.accel(a);
  EXPECT_EQ(g, (std::array<float, 3>{0.1F, 0.2F, 0.3F}));
  EXPECT_EQ(a, (std::array<float, 3>{0.0F, 0.0F, -9.8F}));
}

TEST(SensorInjector, DrawsDependOnlyOnSeedAndOnsetOrderNotOnEffects) {
  SensorInjectorConfig c1{};
  SensorInjectorConfig c2{};
  c2.effect = {SensorEffect::Jump,   SensorEffect::Drift, SensorEffect::Drift,
               SensorEffect::Offset, SensorEffect::Stuck, SensorEffect::Stuck};
  SensorInjector a = make(c1, 9);
  SensorInjector b = make(c2, 9);
  const std::uint8_t m1 = bit(Sensor::Baro) | bit(Sensor::Gyro);
  const std::uint8_t m2 = m1 | bit(Sensor::Gps);
  for (SensorInjector* inj : {&a, &b}) {
    inj->update(0, m1);
    inj->update(4000, m2);
  }
  EXPECT_EQ(a.drawn(), b.drawn());
  const auto first = a.drawn();
  a.restart();
  a.update(0, m1);
  a.update(4000, m2);
  EXPECT_EQ(a.drawn(), first) << "restart replays the stream";
  SensorInjector other = make(c1, 10);
  other.update(0, m1);
  EXPECT_NE(other.drawn()[fc::index_of(Sensor::Baro)], first[fc::index_of(Sensor::Baro)]);
}

TEST(SensorInjector, AnEffectTheSensorDoesNotHaveIsRefused) {
  SensorInjector inj;
  SensorInjectorConfig c{};
  c.effect[fc::index_of(Sensor::Mag)] = SensorEffect::Stuck;
  EXPECT_FALSE(inj.configure(c, 1));
  c = SensorInjectorConfig{};
  c.effect[fc::index_of(Sensor::Airspeed)] = SensorEffect::Loss;
  EXPECT_FALSE(inj.configure(c, 1));
  EXPECT_TRUE(inj.configure(SensorInjectorConfig{}, 1));
}

}  // namespace
