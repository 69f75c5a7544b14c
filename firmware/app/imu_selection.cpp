// SPDX-License-Identifier: MIT
#include "firmware/app/imu_selection.hpp"

#include <span>

namespace fw {
namespace {

std::span<const float, 3> axes(const Eigen::Vector3f& v) {
  return std::span<const float, 3>(v.data(), 3);
}

}  // namespace

const fc::ImuSample& ImuSelection::update(std::uint64_t now_us, const SensorInput& in) {
  const fc::ImuSample* imus[fc::SensorVoter::kMaxSensors] = {&in.imu, &in.imu1};
  for (std::size_t k = 0; k < fc::SensorVoter::kMaxSensors; ++k) {
    const fc::ImuSample& s = *imus[k];
    // Time 0 is no sample (an absent IMU); an unchanged time is no new one.
    if (s.time_us == 0 || s.time_us == last_us_[k]) continue;
    last_us_[k] = s.time_us;
    gyro_.put(k, s.time_us, axes(s.gyro_rad_s));
    accel_.put(k, s.time_us, axes(s.accel_m_s2));
  }
  const std::uint32_t failovers = gyro_.failover_count() + accel_.failover_count();
  const std::size_t g = gyro_.vote(now_us);
  const std::size_t a = accel_.vote(now_us);
  // A first selection (an IMU that never delivered replaced) is no change: ekf2 compares with
  // the selection it had.
  changed_ = gyro_.failover_count() + accel_.failover_count() != failovers;
  if (g == a) return *imus[g];  // one chip's sample as it is (no copy)
  voted_ = *imus[g];
  voted_.accel_m_s2 = imus[a]->accel_m_s2;
  return voted_;
}

}  // namespace fw
