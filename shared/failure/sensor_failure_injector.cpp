// SPDX-License-Identifier: MIT
// Integer decisions and float copies only (part of the Cortex-M3 no-float proof); the float steps
// are called in sensor_effect_output.cpp.
#include "shared/failure/sensor_failure_injector.hpp"

#include <bit>

#include "shared/core/saturating.hpp"

namespace fc {
namespace {

constexpr bool negative(std::uint32_t u, unsigned axis) {
  return ((u >> (31U - axis)) & 1U) != 0U;
}

}  // namespace

bool SensorInjector::configure(const SensorInjectorConfig& config, std::uint32_t seed) {
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    if (!sensor_has_effect(static_cast<Sensor>(i), config.effect[i])) return false;
  }
  config_ = config;
  seeded_.reseed(seed, kSensorEffectStream);
  rng_ = seeded_;
  mask_ = 0;
  captured_ = 0;
  return true;
}

void SensorInjector::update(std::uint64_t now_us, std::uint8_t sensor_mask) {
  now_us_ = now_us;
  const auto mask = static_cast<std::uint8_t>(sensor_mask & ((1U << kSensorCount) - 1U));
  const auto onset = static_cast<std::uint8_t>(mask & ~mask_);
  mask_ = mask;
  captured_ = static_cast<std::uint8_t>(captured_ & mask & ~onset);  // released or new: retake
  for (unsigned rest = onset; rest != 0U; rest &= rest - 1U) {
    const auto i = static_cast<std::size_t>(std::countr_zero(rest));
    drawn_[i] = rng_.next();
    onset_us_[i] = now_us;
  }
}

std::uint32_t SensorInjector::elapsed_us(Sensor s) const {
  const std::uint64_t t0 = onset_us_[index_of(s)];
  const std::uint64_t d = now_us_ >= t0 ? now_us_ - t0 : 0U;
  return saturate_span_us(d);
}

bool SensorInjector::gps_failed(std::span<float, 3> pos_ned_m) {
  const std::size_t i = index_of(Sensor::Gps);
  if (config_.effect[i] == SensorEffect::Loss) return false;
  // Jump: north and east, the height untouched.
  for (unsigned k = 0; k < 2; ++k) {
    pos_ned_m[k] = offset_output(pos_ned_m[k], config_.magnitude[i], negative(drawn_[i], k));
  }
  return true;
}

void SensorInjector::scalar(Sensor s, float& v) {
  // Called for a failed sensor only (the inline airspeed() and baro() test it).
  const std::size_t i = index_of(s);
  const auto bit = static_cast<std::uint8_t>(1U << i);
  switch (config_.effect[i]) {
    case SensorEffect::Stuck:
      if ((captured_ & bit) == 0U) {
        stuck_[i][0] = v;
        captured_ = static_cast<std::uint8_t>(captured_ | bit);
      }
      v = stuck_[i][0];
      break;
    case SensorEffect::Drift:
      v = drift_output(v, config_.magnitude[i], elapsed_us(s), negative(drawn_[i], 0));
      break;
    case SensorEffect::Offset:
      v = offset_output(v, config_.magnitude[i], negative(drawn_[i], 0));
      break;
    case SensorEffect::Loss:
    case SensorEffect::Jump:
      break;  // not effects of a scalar sensor (configure refuses them)
  }
}

void SensorInjector::vector(Sensor s, std::span<float, 3> v) {
  // Called for a failed sensor only (the inline mag(), gyro(), accel() test it).
  const std::size_t i = index_of(s);
  const auto bit = static_cast<std::uint8_t>(1U << i);
  if (config_.effect[i] == SensorEffect::Stuck) {
    if ((captured_ & bit) == 0U) {
      for (unsigned k = 0; k < 3; ++k) stuck_[i][k] = v[k];
      captured_ = static_cast<std::uint8_t>(captured_ | bit);
    }
    for (unsigned k = 0; k < 3; ++k) v[k] = stuck_[i][k];
    return;
  }
  // Offset (the only other effect of a vector sensor): the three signs decided here (bit k of
  // the set for axis k), the three adds in one call.
  const std::uint32_t u = drawn_[i];
  const unsigned negative_axes =
      (negative(u, 0) ? 1U : 0U) | (negative(u, 1) ? 2U : 0U) | (negative(u, 2) ? 4U : 0U);
  offset_output3(v, config_.magnitude[i], negative_axes);
}

}  // namespace fc
