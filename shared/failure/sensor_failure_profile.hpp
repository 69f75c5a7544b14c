// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "shared/failure/failure_params.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// A named sensor failure profile: every FW_AF_SNS_* and sensor effect parameter
/// (kSensorFailureParams, in its order), each at its default unless the profile changes it, so
/// applying a profile gives the same sensor failures whatever was set before. Every profile turns
/// the joint chain on.
struct SensorFailureProfile {
  std::string_view name;
  std::string_view summary;
  std::span<const ParamAssignment> params;
};

namespace sensor_profile_detail {
template <std::size_t N>
constexpr bool all_sensor_params(const std::array<ParamAssignment, N>& changes) {
  for (const ParamAssignment& c : changes) {
    bool known = false;
    for (const ParamDef& d : kSensorFailureParams) known = known || d.name == c.name;
    if (!known) return false;
  }
  return true;
}

/// kSensorFailureParams' defaults with `changes` over them. A default lives in the table only.
template <std::size_t N>
constexpr std::array<ParamAssignment, kSensorFailureParamCount> over_defaults(
    const std::array<ParamAssignment, N>& changes) {
  std::array<ParamAssignment, kSensorFailureParamCount> out{};
  for (std::size_t i = 0; i < kSensorFailureParamCount; ++i) {
    out[i] = {kSensorFailureParams[i].name, kSensorFailureParams[i].default_value};
    for (const ParamAssignment& c : changes) {
      if (c.name == out[i].name) out[i].value = c.value;
    }
  }
  return out;
}

/// Loss of GPS fix, blocked pitot, baro stuck, magnetometer offset, gyro and accelerometer bias
/// jumps (the default effects): the faults an estimator's innovation gates and stuck-value checks
/// should catch.
inline constexpr std::array<ParamAssignment, 1> kJointChanges{{{"FW_AF_SNS_EN", 1.0F}}};
/// The slow faults: GPS position jump, airspeed and baro drifting, gyro and accelerometer stuck.
inline constexpr std::array<ParamAssignment, 6> kDriftChanges{{
    {"FW_AF_SNS_EN", 1.0F},
    {"FW_AF_MODE_GPS", 1.0F},
    {"FW_AF_MODE_ARSP", 1.0F},
    {"FW_AF_MODE_BARO", 1.0F},
    {"FW_AF_MODE_GYRO", 0.0F},
    {"FW_AF_MODE_ACC", 0.0F},
}};
static_assert(all_sensor_params(kJointChanges) && all_sensor_params(kDriftChanges),
              "a sensor profile changes a parameter that is not in kSensorFailureParams");
inline constexpr auto kJoint = over_defaults(kJointChanges);
inline constexpr auto kDrift = over_defaults(kDriftChanges);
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
