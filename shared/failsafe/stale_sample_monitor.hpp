// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>

namespace fc {

/// PX4 v1.10's stale-data rule for a 3-axis sensor (its sensors module's data validator, the one
/// that votes the gyros and accelerometers): one counter over all axes, raised by one for each
/// axis whose sample equals the previous one (|difference| < 1e-6) and cleared by each axis that
/// differs, the axes taken in order; the sensor is stale while the counter exceeds `threshold`
/// (PX4's default 100). So only a sample that repeats on every axis counts up, by 3 a sample:
/// a frozen 3-axis sensor is stale at its 34th repeated sample (102 > 100), while one stuck
/// axis beside two live ones never is.
struct StaleSampleConfig {
  std::uint32_t threshold = 100;  ///< PX4 v1.10's VALUE_EQUAL_COUNT_DEFAULT
};

/// Detection bound for a sensor frozen from sample s0 on (the first sample after onset, which
/// may still differ from the one before): stale on sample s0 + ceil((threshold + 1) / 3), i.e.
/// 34 samples, 136 ms at the 4 ms tick. Latched until reset(). Portable: no heap, no time (one
/// update per sample).
class StaleSampleMonitor {
 public:
  explicit StaleSampleMonitor(const StaleSampleConfig& config = {}) : config_(config) {}

  /// One sample. Non-finite values never compare equal, so they count as live. True once stale.
  bool update(std::span<const float, 3> sample);
  void reset() { *this = StaleSampleMonitor(config_); }

  bool stale() const { return stale_; }
  /// PX4's equal-value counter.
  std::uint32_t equal_count() const { return equal_count_; }
  /// Samples the bound allows after the first frozen one: ceil((threshold + 1) / 3).
  static constexpr std::uint32_t samples_to_stale(const StaleSampleConfig& c) {
    return (c.threshold + 1U + 2U) / 3U;
  }

 private:
  StaleSampleConfig config_;
  float last_[3] = {0.0F, 0.0F, 0.0F};
  std::uint32_t equal_count_ = 0;
  bool started_ = false;
  bool stale_ = false;
};

}  // namespace fc
