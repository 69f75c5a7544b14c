// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/failsafe/stale_sample_monitor.hpp"

namespace fc {

/// Why a voted sensor failed (SensorVoter::faults(), a bit set; PX4 v1.10's DataValidator
/// error flags where it has one).
namespace voter_fault {
inline constexpr std::uint8_t kStale = 0x01;      ///< ERROR_FLAG_STALE_DATA (StaleSampleMonitor)
inline constexpr std::uint8_t kTimeout = 0x02;    ///< ERROR_FLAG_TIMEOUT: no new sample in time
inline constexpr std::uint8_t kNonFinite = 0x04;  ///< a NaN or infinite axis (ours: see below)
}  // namespace voter_fault

struct SensorVoterConfig {
  /// PX4 v1.10's equal-value rule and its default count (the gyro and accelerometer voters keep
  /// it: the sensors module raises it only for the magnetometer).
  StaleSampleConfig stale{};
  /// A sensor that had samples and has none newer than this is failed: DataValidator's default
  /// 20 ms, which the v1.10 sensors module keeps for the gyros and accelerometers outside HIL.
  std::uint32_t timeout_us = 20'000;
};

/// PX4 v1.10's sensor voter (the sensors module's DataValidatorGroup and its failover rule) for
/// one kind of 3-axis sensor on up to kMaxSensors chips, reduced to what this board has: each
/// sensor validated on its own samples (stale, timeout and, our addition, non-finite), the
/// selected one kept while it is healthy, and on its failure the lowest-index healthy one taken,
/// counted (PX4's failover count) with its time. A failed sensor stays failed: PX4 drops its
/// priority to the minimum ("reduce priority of failed sensor to the minimum"), so that it is
/// taken again only when nothing better is left; here it is never taken again. There is no error
/// density (the drivers report no error count) and no confidence: with one rule per fault a
/// sensor is healthy or not. Index 0 is the primary (the board's first IMU). Portable: no heap,
/// integer time.
class SensorVoter {
 public:
  /// FMUv5 carries three IMUs; SITL simulates two and HIL sends one (HIL_SENSOR).
  static constexpr std::size_t kMaxSensors = 2;

  explicit SensorVoter(const SensorVoterConfig& config = {});

  /// A new sample of sensor `index` (< kMaxSensors), taken at `time_us`: the stale and
  /// non-finite checks. A failed sensor's samples are ignored.
  void put(std::size_t index, std::uint64_t time_us, std::span<const float, 3> sample);
  /// The timeouts at `now_us`, then the selection (see the class). Returns the selected index;
  /// with no healthy sensor left the last selected one stays (all_failed() says so).
  std::size_t vote(std::uint64_t now_us);

  std::size_t selected() const { return selected_; }
  /// voter_fault bits of sensor `index` (0: healthy), latched.
  std::uint8_t faults(std::size_t index) const { return sensors_[index].faults; }
  bool failed(std::size_t index) const { return sensors_[index].faults != 0U; }
  /// Sensor `index` has delivered a sample.
  bool present(std::size_t index) const { return sensors_[index].seen; }
  /// Every sensor that delivered a sample has failed (nothing to fail over to).
  bool all_failed() const;
  /// Failovers (switches away from a failed sensor) and the time of the last one (0: none).
  std::uint32_t failover_count() const { return failovers_; }
  std::uint64_t last_failover_us() const { return last_failover_us_; }
  /// When a sensor first failed (0: none), and which.
  std::uint64_t first_failure_us() const { return first_failure_us_; }
  std::size_t first_failed() const { return first_failed_; }

 private:
  struct Sensor {
    StaleSampleMonitor stale{};
    std::uint64_t last_us = 0;
    std::uint8_t faults = 0;
    bool seen = false;
  };
  void fail(std::size_t index, std::uint8_t fault, std::uint64_t now_us);
  bool healthy(std::size_t index) const { return sensors_[index].seen && !failed(index); }

  SensorVoterConfig config_;
  std::array<Sensor, kMaxSensors> sensors_{};
  std::size_t selected_ = 0;
  std::size_t first_failed_ = 0;
  std::uint32_t failovers_ = 0;
  std::uint64_t last_failover_us_ = 0;
  std::uint64_t first_failure_us_ = 0;
};

}  // namespace fc
