// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/params/param_store.hpp"
#include "shared/ulog/topics.hpp"
#include "shared/ulog/ulog_writer.hpp"

namespace fc::ulog {

/// Identification logged as ULog info messages at the start of a flight (PX4 v1.10's keys).
struct FlightLogInfo {
  std::string_view sys_name = "fwfail";  ///< "sys_name"
  std::string_view ver_hw = "SITL";      ///< "ver_hw": board or "SITL"
  std::string_view ver_sw;               ///< "ver_sw": software version, empty = not logged
  std::string_view sys_uuid;             ///< "sys_uuid": the vehicle's id, empty = not logged
  std::int32_t time_ref_utc = 0;         ///< "time_ref_utc": local time - UTC, s (always logged)
  std::string_view sys_toolchain;        ///< "sys_toolchain", empty = not logged
  std::string_view log_type;             ///< "log_type" e.g. "flight", empty = not logged
  std::uint8_t rcac_channels = 3;  ///< rcac_status instances to subscribe (<= kMaxRcacChannels)
};

/// One flight's ULog: every testbed topic, its info and parameters, in a fixed layout.
///
///   FlightLog log{sink};
///   log.begin(0, info, &params);            // header, info, formats, parameters, subscriptions
///   log.log(attitude); log.log(outputs); ...
class FlightLog {
 public:
  static constexpr std::uint8_t kMaxRcacChannels = 5;  ///< one per fc::RcacAxis

  explicit FlightLog(ByteSink sink) : writer_(sink) {}

  /// Writes the definitions section and subscribes every topic. `params` may be null.
  WriteError begin(std::uint64_t start_timestamp_us, const FlightLogInfo& info,
                   const ParamStore* params);

  WriteError log(const VehicleAttitude& s) { return writer_.write(ids_.attitude, s); }
  WriteError log(const VehicleAngularVelocity& s) {
    return writer_.write(ids_.angular_velocity, s);
  }
  WriteError log(const VehicleAttitudeSetpoint& s) {
    return writer_.write(ids_.attitude_setpoint, s);
  }
  WriteError log(const VehicleRatesSetpoint& s) { return writer_.write(ids_.rates_setpoint, s); }
  WriteError log(const VehicleLocalPosition& s) { return writer_.write(ids_.local_position, s); }
  WriteError log(const VehicleGlobalPosition& s) { return writer_.write(ids_.global_position, s); }
  WriteError log(const VehicleGpsPosition& s) { return writer_.write(ids_.gps_position, s); }
  WriteError log(const VehicleStatus& s) { return writer_.write(ids_.status, s); }
  WriteError log(const Airspeed& s) { return writer_.write(ids_.airspeed, s); }
  WriteError log(const SensorCombined& s) { return writer_.write(ids_.sensor_combined, s); }
  WriteError log(const ActuatorOutputs& s) { return writer_.write(ids_.actuator_outputs, s); }
  WriteError log(const ActuatorNormalised& s) { return writer_.write(ids_.actuator_normalised, s); }
  WriteError log(const FailureState& s) { return writer_.write(ids_.failure_state, s); }
  WriteError log(const EstimatorStatus& s) { return writer_.write(ids_.estimator_status, s); }
  WriteError log(const GeofenceResult& s) { return writer_.write(ids_.geofence_result, s); }
  /// The instance is s.channel.
  WriteError log(const RcacStatus& s);
  WriteError log_text(LogLevel level, std::uint64_t timestamp_us, std::string_view text) {
    return writer_.write_log(level, timestamp_us, text);
  }

  const UlogWriter& writer() const { return writer_; }

 private:
  static constexpr std::uint16_t kNone = 0xFFFF;
  struct Ids {
    std::uint16_t attitude = kNone;
    std::uint16_t angular_velocity = kNone;
    std::uint16_t attitude_setpoint = kNone;
    std::uint16_t rates_setpoint = kNone;
    std::uint16_t local_position = kNone;
    std::uint16_t global_position = kNone;
    std::uint16_t gps_position = kNone;
    std::uint16_t status = kNone;
    std::uint16_t airspeed = kNone;
    std::uint16_t sensor_combined = kNone;
    std::uint16_t actuator_outputs = kNone;
    std::uint16_t actuator_normalised = kNone;
    std::uint16_t failure_state = kNone;
    std::uint16_t estimator_status = kNone;
    std::uint16_t geofence_result = kNone;
    std::array<std::uint16_t, kMaxRcacChannels> rcac{kNone, kNone, kNone, kNone, kNone};
  };

  UlogWriter writer_;
  Ids ids_{};
  std::uint8_t rcac_channels_ = 0;
};

}  // namespace fc::ulog
