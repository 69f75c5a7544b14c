// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <span>
#include <string_view>

#include "shared/params/param_store.hpp"

namespace fc {

/// A named sensor failure profile: FW_AF_SNS_* and sensor effect values over the defaults of
/// kSensorFailureParams. Every profile names every one of them and turns the joint chain on.
struct SensorFailureProfile {
  std::string_view name;
  std::string_view summary;
  std::span<const ParamAssignment> params;
};

namespace sensor_profile_detail {
/// Loss of GPS fix, blocked pitot, baro stuck, magnetometer offset, gyro and accelerometer bias
/// jumps: the faults an estimator's innovation gates and stuck-value checks should catch.
inline constexpr std::array<ParamAssignment, 14> kJoint{{
    {"FW_AF_SNS_EN", 1.0F},
    {"FW_AF_SNS_ORDER", 3.0F},
    {"FW_AF_SNS_W", 1.0F},
    {"FW_AF_MODE_GPS", 0.0F},
    {"FW_AF_MODE_ARSP", 0.0F},
    {"FW_AF_MODE_BARO", 0.0F},
    {"FW_AF_MODE_GYRO", 1.0F},
    {"FW_AF_MODE_ACC", 1.0F},
    {"FW_AF_GPS_JUMP", 50.0F},
    {"FW_AF_ARSP_DRIFT", 0.5F},
    {"FW_AF_BARO_DRIFT", 0.5F},
    {"FW_AF_MAG_OFS", 0.3F},
    {"FW_AF_GYRO_BIAS", 0.05F},
    {"FW_AF_ACC_BIAS", 0.5F},
}};
/// The slow faults: GPS position jump, airspeed and baro drifting, gyro and accelerometer stuck.
inline constexpr std::array<ParamAssignment, 14> kDrift{{
    {"FW_AF_SNS_EN", 1.0F},
    {"FW_AF_SNS_ORDER", 3.0F},
    {"FW_AF_SNS_W", 1.0F},
    {"FW_AF_MODE_GPS", 1.0F},
    {"FW_AF_MODE_ARSP", 1.0F},
    {"FW_AF_MODE_BARO", 1.0F},
    {"FW_AF_MODE_GYRO", 0.0F},
    {"FW_AF_MODE_ACC", 0.0F},
    {"FW_AF_GPS_JUMP", 50.0F},
    {"FW_AF_ARSP_DRIFT", 0.5F},
    {"FW_AF_BARO_DRIFT", 0.5F},
    {"FW_AF_MAG_OFS", 0.3F},
    {"FW_AF_GYRO_BIAS", 0.05F},
    {"FW_AF_ACC_BIAS", 0.5F},
}};
inline constexpr std::array<SensorFailureProfile, 2> kProfiles{{
    {"joint", "GPS loss, pitot blocked, baro stuck, mag offset, gyro and accel bias jumps", kJoint},
    {"drift", "GPS jump, airspeed and baro drift, gyro and accel stuck", kDrift},
}};
}  // namespace sensor_profile_detail

constexpr std::span<const SensorFailureProfile> sensor_failure_profiles() {
  return sensor_profile_detail::kProfiles;
}
constexpr const SensorFailureProfile* find_sensor_failure_profile(std::string_view name) {
  for (const SensorFailureProfile& p : sensor_profile_detail::kProfiles) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace fc
