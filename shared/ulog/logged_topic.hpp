// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace fc::ulog {

/// The topics a flight log samples on a clock (failure_state is not one: it is logged per change).
enum class LoggedTopic : std::uint8_t {
  VehicleAttitude,
  VehicleAngularVelocity,
  VehicleAttitudeSetpoint,
  VehicleRatesSetpoint,
  VehicleLocalPosition,
  VehicleGlobalPosition,
  VehicleGpsPosition,
  VehicleStatus,
  Airspeed,
  SensorCombined,
  ActuatorOutputs,
  ActuatorNormalised,  ///< testbed
  RcacStatus,          ///< testbed, every instance at once
  EstimatorStatus,     ///< only when the application flies on its onboard estimate
};
inline constexpr std::size_t kLoggedTopicCount = 14;

/// A topic's minimum time between two logged samples, us; 0 = every sample the topic has.
struct TopicInterval {
  LoggedTopic topic;
  std::uint32_t interval_us;
};

/// PX4 v1.10's logger, default profile (SDLOG_PROFILE bit 0, its add_default_topics list), for
/// the PX4 topics we log: interval in ms there, us here. Not taken: the SITL build's 10 ms for
/// vehicle_angular_velocity (the flight application is the board's), and the estimator-replay
/// profile that v1.10's SDLOG_PROFILE default 3 adds, which logs sensor_combined, airspeed,
/// vehicle_status and every GPS fix at full rate for EKF2 replay (our estimator is not EKF2).
inline constexpr std::array<TopicInterval, 12> kPx4DefaultIntervals{{
    {LoggedTopic::VehicleAttitude, 50'000},
    {LoggedTopic::VehicleAngularVelocity, 20'000},
    {LoggedTopic::VehicleAttitudeSetpoint, 100'000},
    {LoggedTopic::VehicleRatesSetpoint, 20'000},
    {LoggedTopic::VehicleLocalPosition, 100'000},
    {LoggedTopic::VehicleGlobalPosition, 200'000},
    {LoggedTopic::VehicleGpsPosition, 0},  // every fix
    {LoggedTopic::VehicleStatus, 200'000},
    {LoggedTopic::Airspeed, 200'000},
    {LoggedTopic::SensorCombined, 100'000},
    {LoggedTopic::ActuatorOutputs, 100'000},
    {LoggedTopic::EstimatorStatus, 200'000},
}};

/// The testbed's own periodic topics: logged at an interval the caller chooses.
inline constexpr std::array<LoggedTopic, 2> kResearchTopics{LoggedTopic::ActuatorNormalised,
                                                            LoggedTopic::RcacStatus};

constexpr std::size_t index_of(LoggedTopic t) {
  return static_cast<std::size_t>(t);
}

namespace detail {
/// Every topic is in exactly one of the two lists above.
constexpr bool each_topic_once() {
  std::array<int, kLoggedTopicCount> seen{};
  for (const TopicInterval& e : kPx4DefaultIntervals) {
    if (index_of(e.topic) >= kLoggedTopicCount) return false;
    ++seen[index_of(e.topic)];
  }
  for (LoggedTopic t : kResearchTopics) {
    if (index_of(t) >= kLoggedTopicCount) return false;
    ++seen[index_of(t)];
  }
  for (int n : seen) {
    if (n != 1) return false;
  }
  return true;
}
}  // namespace detail
static_assert(detail::each_topic_once(), "a logged topic has no interval, or two");

}  // namespace fc::ulog
