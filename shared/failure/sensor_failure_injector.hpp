// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <span>

#include "shared/failure/failure_component.hpp"
#include "shared/failure/sensor_failure_effect.hpp"
#include "shared/failure/xoshiro128ss.hpp"

namespace fc {

/// The sensor injector's effect stream: SplitMix64 stream 2 of FW_AF_SEED (states 0, actuators 1).
inline constexpr std::uint32_t kSensorEffectStream = 2;

/// Settings of the sensor injector (FW_AF_MODE_<SNS> and the magnitudes; failure_params.hpp).
struct SensorInjectorConfig {
  std::array<SensorEffect, kSensorCount> effect{SensorEffect::Loss,   SensorEffect::Stuck,
                                                SensorEffect::Stuck,  SensorEffect::Offset,
                                                SensorEffect::Offset, SensorEffect::Offset};
  /// Per sensor, in its own unit: GPS jump m per horizontal axis; airspeed drift m/s per s; baro
  /// drift m per s; magnetometer offset gauss per axis; gyro bias rad/s per axis; accelerometer
  /// bias m/s^2 per axis. Unused by Stuck and Loss. The parameters' defaults (failure_params.hpp).
  std::array<float, kSensorCount> magnitude{50.0F, 0.5F, 0.5F, 0.3F, 0.02F, 0.5F};
};

/// Applies the joint chain's sensor mask to sensor samples, between the sensor drivers (or the
/// HIL sensor decode) and the estimator. It takes a minimal view of the samples (plain floats,
/// the estimator's units and frames) so that the flight code's failure library needs nothing of
/// the estimator: the caller passes fc::GpsSample::pos_ned_m.data() and the like.
///
/// update() runs once per tick after the chain decided; at each onset (a sensor bit turning on)
/// it draws one 32-bit word u per newly failed sensor, in sensor order, whatever the effect (so a
/// sensor's draw does not depend on the others' effects), and keeps the onset time. The signs:
/// bit 31 of u for a drift and for the north axis of a jump or the first axis of an offset, bit 30
/// for east / the second axis, bit 29 for the third; a set bit is negative. A Stuck sensor holds
/// the first sample it is given after onset. The decisions are integer only (Cortex-M3 proof); the
/// float arithmetic (an add, a scaled add for drift) is in sensor_effect_output.cpp.
class SensorInjector {
 public:
  /// False (nothing changes) when an effect is not one its sensor has (kSensorEffectChoices).
  bool configure(const SensorInjectorConfig& config, std::uint32_t seed);
  /// Restarts the effect stream from the seed (at every switch-on, like the chain).
  void restart() {
    rng_ = seeded_;
    mask_ = 0;
  }

  /// `sensor_mask`: bit i = Sensor i failed (sensors_of() of the joint mask).
  void update(std::uint64_t now_us, std::uint8_t sensor_mask);
  /// update() with the mask it already has: only the clock of the drifts moves.
  void set_time(std::uint64_t now_us) { now_us_ = now_us; }

  /// False: the sample is lost (drop it). Otherwise the position may have jumped.
  /// Inline: a sensor that has not failed costs its test only (no call).
  bool gps(std::span<float, 3> pos_ned_m) { return !failed(Sensor::Gps) || gps_failed(pos_ned_m); }
  void airspeed(float& tas_m_s) {
    if (failed(Sensor::Airspeed)) scalar(Sensor::Airspeed, tas_m_s);
  }
  void baro(float& alt_m) {
    if (failed(Sensor::Baro)) scalar(Sensor::Baro, alt_m);
  }
  void mag(std::span<float, 3> field_gauss) {
    if (failed(Sensor::Mag)) vector(Sensor::Mag, field_gauss);
  }
  void gyro(std::span<float, 3> rate_rad_s) {
    if (failed(Sensor::Gyro)) vector(Sensor::Gyro, rate_rad_s);
  }
  void accel(std::span<float, 3> accel_m_s2) {
    if (failed(Sensor::Accel)) vector(Sensor::Accel, accel_m_s2);
  }

  std::uint8_t mask() const { return mask_; }
  /// The word drawn at each sensor's last onset.
  const std::array<std::uint32_t, kSensorCount>& drawn() const { return drawn_; }
  SensorEffect effect(Sensor s) const { return config_.effect[index_of(s)]; }

 private:
  bool failed(Sensor s) const { return ((mask_ >> index_of(s)) & 1U) != 0U; }
  /// The failed GPS: false when its effect is a loss, else the jump applied.
  bool gps_failed(std::span<float, 3> pos_ned_m);
  /// The effect of failed sensor `s` (the caller tested failed(s)).
  void scalar(Sensor s, float& v);
  void vector(Sensor s, std::span<float, 3> v);
  /// Time since the sensor's onset, us, saturated at 2^32 - 1 (71 min).
  std::uint32_t elapsed_us(Sensor s) const;

  SensorInjectorConfig config_{};
  Xoshiro128ss seeded_{};
  Xoshiro128ss rng_{};
  std::array<std::uint32_t, kSensorCount> drawn_{};
  std::array<std::uint64_t, kSensorCount> onset_us_{};
  std::array<std::array<float, 3>, kSensorCount> stuck_{};
  std::uint64_t now_us_ = 0;
  std::uint8_t mask_ = 0;
  std::uint8_t captured_ = 0;  ///< bit i: sensor i's stuck value is taken
};

// sensor_effect_output.cpp (float):
/// v + m, or v - m when `negative`.
float offset_output(float v, float m, bool negative);
/// offset_output on each axis k of v, negative when bit k of `negative_axes` is set.
void offset_output3(std::span<float, 3> v, float m, unsigned negative_axes);
/// v +/- rate * elapsed_us * 1e-6.
float drift_output(float v, float rate_per_s, std::uint32_t elapsed_us, bool negative);

}  // namespace fc
