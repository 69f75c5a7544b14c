// SPDX-License-Identifier: MIT
#include "shared/ulog/flight_log.hpp"

namespace fc::ulog {

WriteError FlightLog::begin(std::uint64_t start_timestamp_us, const FlightLogInfo& info,
                            const ParamStore* params) {
  if (info.rcac_channels > kMaxRcacChannels) return WriteError::TooMany;
    // Stops at the first error; the caller reports it (the writer has counted it).
#define FC_ULOG_TRY(expr)                                                \
  do {                                                                   \
    if (const WriteError e_ = (expr); e_ != WriteError::None) return e_; \
  } while (false)
  FC_ULOG_TRY(writer_.write_header(start_timestamp_us));
  FC_ULOG_TRY(writer_.write_info_string("sys_name", info.sys_name));
  FC_ULOG_TRY(writer_.write_info_string("ver_hw", info.ver_hw));
  if (!info.ver_sw.empty()) FC_ULOG_TRY(writer_.write_info_string("ver_sw", info.ver_sw));
  if (!info.sys_uuid.empty()) FC_ULOG_TRY(writer_.write_info_string("sys_uuid", info.sys_uuid));
  FC_ULOG_TRY(writer_.write_info_int32("time_ref_utc", info.time_ref_utc));
  if (!info.sys_toolchain.empty())
    FC_ULOG_TRY(writer_.write_info_string("sys_toolchain", info.sys_toolchain));
  if (!info.log_type.empty()) FC_ULOG_TRY(writer_.write_info_string("log_type", info.log_type));
  for (std::string_view f : kTestbedFormats) FC_ULOG_TRY(writer_.write_format(f));
  if (params != nullptr) {
    const auto defs = params->defs();
    for (std::size_t i = 0; i < defs.size(); ++i) {
      if (defs[i].type == ParamType::Int32) {
        FC_ULOG_TRY(writer_.write_parameter_int32(defs[i].name, params->get_int(defs[i].name)));
      } else {
        FC_ULOG_TRY(writer_.write_parameter_float(defs[i].name, params->value(i)));
      }
    }
  }
  FC_ULOG_TRY(writer_.add_subscription<VehicleAttitude>(0, ids_.attitude));
  FC_ULOG_TRY(writer_.add_subscription<VehicleAngularVelocity>(0, ids_.angular_velocity));
  FC_ULOG_TRY(writer_.add_subscription<VehicleAttitudeSetpoint>(0, ids_.attitude_setpoint));
  FC_ULOG_TRY(writer_.add_subscription<VehicleRatesSetpoint>(0, ids_.rates_setpoint));
  FC_ULOG_TRY(writer_.add_subscription<VehicleLocalPosition>(0, ids_.local_position));
  FC_ULOG_TRY(writer_.add_subscription<VehicleGlobalPosition>(0, ids_.global_position));
  FC_ULOG_TRY(writer_.add_subscription<VehicleGpsPosition>(0, ids_.gps_position));
  FC_ULOG_TRY(writer_.add_subscription<VehicleStatus>(0, ids_.status));
  FC_ULOG_TRY(writer_.add_subscription<Airspeed>(0, ids_.airspeed));
  FC_ULOG_TRY(writer_.add_subscription<SensorCombined>(0, ids_.sensor_combined));
  FC_ULOG_TRY(writer_.add_subscription<ActuatorOutputs>(0, ids_.actuator_outputs));
  FC_ULOG_TRY(writer_.add_subscription<ActuatorNormalised>(0, ids_.actuator_normalised));
  FC_ULOG_TRY(writer_.add_subscription<FailureState>(0, ids_.failure_state));
  FC_ULOG_TRY(writer_.add_subscription<EstimatorStatus>(0, ids_.estimator_status));
  FC_ULOG_TRY(writer_.add_subscription<GeofenceResult>(0, ids_.geofence_result));
  for (std::uint8_t c = 0; c < info.rcac_channels; ++c) {
    FC_ULOG_TRY(writer_.add_subscription<RcacStatus>(c, ids_.rcac[c]));
  }
#undef FC_ULOG_TRY
  rcac_channels_ = info.rcac_channels;
  return WriteError::None;
}

WriteError FlightLog::log(const RcacStatus& s) {
  if (s.channel >= rcac_channels_) return WriteError::UnknownSubscription;
  return writer_.write(ids_.rcac[s.channel], s);
}

}  // namespace fc::ulog
