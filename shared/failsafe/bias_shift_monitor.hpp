// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>

namespace fc {

/// A bias jump seen through the estimator: its bias estimate (gyro or accelerometer, 3 axes)
/// leaves a slow reference by more than `threshold` on some axis. The reference is the
/// estimate low-passed with time constant `tau_us`, so the slow random walk of a healthy
/// sensor's bias is followed while a step, which the estimator learns within seconds, stands
/// out. PX4 v1.10 has no such check (EKF2 learns the bias and says nothing).
struct BiasShiftConfig {
  float threshold = 0.0F;    ///< |estimate - reference| on one axis, in the bias' unit
  std::uint32_t tau_us = 0;  ///< the reference's time constant, us
};

/// Detection bound, for an estimate x that moves from x0 at onset t0: a = dt / tau,
/// n updates after t0, M the largest |x - x0| so far on an axis and c0 = |reference - x0| at t0.
/// The reference is a convex mix of its value at t0 (weight (1 - a)^n) and the estimates since
/// (the rest), so |reference - x0| <= (1 - a)^n c0 + (1 - (1 - a)^n) M, and the check has fired
/// at the latest on the first update where |x - x0| - (1 - (1 - a)^n) M - (1 - a)^n c0 exceeds
/// `threshold` on some axis. Latched until reset(). Portable: no heap, takes dt.
class BiasShiftMonitor {
 public:
  explicit BiasShiftMonitor(const BiasShiftConfig& config) : config_(config) {}

  /// One update `dt_us` after the last with the estimator's bias estimate; the first update
  /// sets the reference. A non-finite estimate restarts it. True once shifted.
  bool update(std::uint32_t dt_us, std::span<const float, 3> estimate);
  void reset() { *this = BiasShiftMonitor(config_); }

  bool shifted() const { return shifted_; }
  /// The reference on axis k.
  float reference(unsigned k) const { return ref_[k]; }
  /// The low-pass weight of one update of `dt_us`: a = dt / tau (at most 1).
  float weight(std::uint32_t dt_us) const;
  const BiasShiftConfig& config() const { return config_; }

 private:
  BiasShiftConfig config_;
  float ref_[3] = {0.0F, 0.0F, 0.0F};
  bool started_ = false;
  bool shifted_ = false;
};

}  // namespace fc
