// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

/// A barometer drifting from the GPS height: the estimator's baro innovation test taken against
/// the GPS height instead of its own estimate (which follows the barometer, its height source,
/// and so never refuses a slow drift). The baro-minus-GPS height difference has an offset
/// (weather, the datum) that a first-order low-pass with `offset_tau_s` learns; the residual
/// fails the test while |residual| > gate * sqrt(baro_noise^2 + gps_noise^2), and a fault is
/// declared after `time_us` of continuous failure.
struct BaroDriftConfig {
  float gate = 5.0F;                  ///< EKF2_BARO_GATE, standard deviations
  float baro_noise_m = 2.0F;          ///< EKF2_BARO_NOISE, m
  float gps_noise_m = 0.75F;          ///< GPS height noise: 1.5 x EKF2_GPS_P_NOISE, EKF2's floor, m
  float offset_tau_s = 100.0F;        ///< the offset's time constant, s
  std::uint32_t time_us = 1'000'000;  ///< continuous failure before the fault, us

  /// The residual's limit, m.
  float limit_m() const;
};

/// Detection bound for a drift of rate r (m/s) from t0 on a clean difference: the residual is
/// r tau (1 - exp(-t/tau)), over the limit L at t = -tau ln(1 - L / (r tau)) (never when
/// r tau <= L: a drift slower than L / tau is the weather's), then time_us and one sample, give or
/// take the GPS height's noise. Latched until reset(). Portable: no heap, takes dt (integer time).
class BaroDriftMonitor {
 public:
  explicit BaroDriftMonitor(const BaroDriftConfig& config = {}) : config_(config) {}

  /// One GPS sample `dt_us` after the last: the barometer's latest altitude and the GPS height
  /// (m, up). A non-finite input skips the sample and restarts the failure window. True once
  /// failed.
  bool update(std::uint32_t dt_us, float baro_alt_m, float gps_height_m);
  void reset() { *this = BaroDriftMonitor(config_); }

  bool failed() const { return failed_; }
  /// baro - GPS height - learned offset at the last sample, m.
  float residual_m() const { return residual_m_; }

 private:
  BaroDriftConfig config_;
  float offset_m_ = 0.0F;
  float residual_m_ = 0.0F;
  std::uint32_t over_us_ = 0;  ///< since the first sample over the limit
  bool over_ = false;
  bool started_ = false;
  bool failed_ = false;
};

}  // namespace fc
