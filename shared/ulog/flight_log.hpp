// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/params/param_store.hpp"
#include "shared/ulog/topics.hpp"
#include "shared/ulog/ulog_writer.hpp"

namespace fc::ulog {

/// Identification logged as ULog info messages at the start of a flight.
struct FlightLogInfo {
  std::string_view sys_name = "fwfail";  ///< "sys_name"
  std::string_view ver_hw = "SITL";      ///< "ver_hw": board or "SITL"
  std::string_view ver_sw;               ///< "ver_sw": git revision, empty = not logged
  std::string_view sys_toolchain;        ///< "sys_toolchain", empty = not logged
  std::string_view log_type;             ///< "log_type" e.g. "flight", empty = not logged
  std::uint8_t rcac_channels = 3;  ///< rcac_status instances to subscribe (<= kMaxRcacChannels)
};

/// One flight's ULog: every testbed topic, its info and parameters, in a fixed layout.
///
///   FlightLog log{sink};
///   log.begin(0, info, &params);            // header, info, formats, parameters, subscriptions
///   log.log(attitude); log.log(outputs, ActuatorOutputs::kApplied); ...
class FlightLog {
 public:
  static constexpr std::uint8_t kMaxRcacChannels = 5;  ///< one per fc::RcacAxis

  explicit FlightLog(ByteSink sink) : writer_(sink) {}

  /// Writes the definitions section and subscribes every topic. `params` may be null.
  WriteError begin(std::uint64_t start_timestamp_us, const FlightLogInfo& info,
                   const ParamStore* params);

  WriteError log(const VehicleAttitude& s) { return writer_.write(ids_.attitude, s); }
  WriteError log(const VehicleAttitudeSetpoint& s) {
    return writer_.write(ids_.attitude_setpoint, s);
  }
  WriteError log(const VehicleLocalPosition& s) { return writer_.write(ids_.local_position, s); }
  WriteError log(const FailureState& s) { return writer_.write(ids_.failure_state, s); }
  WriteError log(const Airspeed& s) { return writer_.write(ids_.airspeed, s); }
  /// `instance`: ActuatorOutputs::kCommanded (before the injector) or kApplied (after).
  WriteError log(const ActuatorOutputs& s, std::uint8_t instance);
  /// The instance is s.channel.
  WriteError log(const RcacStatus& s);
  WriteError log_text(LogLevel level, std::uint64_t timestamp_us, std::string_view text) {
    return writer_.write_log(level, timestamp_us, text);
  }

  const UlogWriter& writer() const { return writer_; }

 private:
  struct Ids {
    std::uint16_t attitude = 0xFFFF;
    std::uint16_t attitude_setpoint = 0xFFFF;
    std::uint16_t local_position = 0xFFFF;
    std::array<std::uint16_t, 2> actuator_outputs{0xFFFF, 0xFFFF};
    std::uint16_t failure_state = 0xFFFF;
    std::array<std::uint16_t, kMaxRcacChannels> rcac{0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF, 0xFFFF};
    std::uint16_t airspeed = 0xFFFF;
  };

  UlogWriter writer_;
  Ids ids_{};
  std::uint8_t rcac_channels_ = 0;
};

}  // namespace fc::ulog
