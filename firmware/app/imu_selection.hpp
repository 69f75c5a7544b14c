// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/app/sensor_input.hpp"
#include "shared/failsafe/sensor_voter.hpp"

namespace fw {

/// The IMU the estimator flies on, as PX4 v1.10's sensors module chooses it: one voter for the
/// gyros and one for the accelerometers (fc::SensorVoter: stale, timeout, non-finite; the
/// primary, IMU 0, kept while healthy; failover to IMU 1 on its failure, never back), the
/// estimator's sample built from the selected gyro and the selected accelerometer (its time and
/// dt the gyro's). With one IMU (HIL: SensorInput::imu1 absent) the voters have nothing to fail
/// over to and the estimator gets IMU 0 as before, stale or not (reported). Detection bounds:
/// stale on the 34th repeated sample (136 ms at the 4 ms tick), silent for more than 20 ms
/// (the 6th tick without a sample), non-finite on the sample; the switch on that tick.
class ImuSelection {
 public:
  /// This tick's samples. Returns the estimator's sample (valid until the next update and while
  /// `in` lives).
  const fc::ImuSample& update(std::uint64_t now_us, const SensorInput& in);

  const fc::SensorVoter& gyro() const { return gyro_; }
  const fc::SensorVoter& accel() const { return accel_; }
  /// The gyro or the accelerometer failed over on the last update: PX4 v1.10's ekf2 resets its
  /// IMU bias states when sensor_selection's gyro or accel device id changes.
  bool changed() const { return changed_; }

 private:
  fc::SensorVoter gyro_{};
  fc::SensorVoter accel_{};
  fc::ImuSample voted_{};  ///< gyro and accelerometer from different IMUs
  std::uint64_t last_us_[fc::SensorVoter::kMaxSensors] = {0, 0};
  bool changed_ = false;
};

}  // namespace fw
