// SPDX-License-Identifier: MIT
#include "shared/failsafe/sensor_voter.hpp"

#include <cmath>

namespace fc {

SensorVoter::SensorVoter(const SensorVoterConfig& config) : config_(config) {
  for (Sensor& s : sensors_) s.stale = StaleSampleMonitor(config_.stale);
}

void SensorVoter::fail(std::size_t index, std::uint8_t fault, std::uint64_t now_us) {
  if (sensors_[index].faults == 0U && first_failure_us_ == 0) {
    first_failure_us_ = now_us;
    first_failed_ = index;
  }
  sensors_[index].faults |= fault;
}

void SensorVoter::put(std::size_t index, std::uint64_t time_us, std::span<const float, 3> sample) {
  Sensor& s = sensors_[index];
  if (s.faults != 0U) return;
  s.seen = true;
  s.last_us = time_us;
  if (!std::isfinite(sample[0]) || !std::isfinite(sample[1]) || !std::isfinite(sample[2])) {
    fail(index, voter_fault::kNonFinite, time_us);
    return;
  }
  if (s.stale.update(sample)) fail(index, voter_fault::kStale, time_us);
}

bool SensorVoter::all_failed() const {
  bool any = false;
  for (std::size_t k = 0; k < kMaxSensors; ++k) {
    if (healthy(k)) return false;
    any = any || sensors_[k].seen;
  }
  return any;
}

std::size_t SensorVoter::vote(std::uint64_t now_us) {
  for (std::size_t k = 0; k < kMaxSensors; ++k) {
    const Sensor& s = sensors_[k];
    if (s.seen && s.faults == 0U && now_us > s.last_us && now_us - s.last_us > config_.timeout_us) {
      fail(k, voter_fault::kTimeout, now_us);
    }
  }
  if (healthy(selected_)) return selected_;
  for (std::size_t k = 0; k < kMaxSensors; ++k) {
    if (!healthy(k)) continue;
    // A switch away from a failed sensor is a failover; from one that never delivered (a
    // sensor starting late) it is the first selection.
    if (failed(selected_)) {
      ++failovers_;
      last_failover_us_ = now_us;
    }
    selected_ = k;
    break;
  }
  return selected_;
}

}  // namespace fc
