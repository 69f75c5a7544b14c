// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <string_view>

#include "shared/ulog/actuator_normalised.hpp"
#include "shared/ulog/actuator_outputs.hpp"
#include "shared/ulog/airspeed.hpp"
#include "shared/ulog/estimator_status.hpp"
#include "shared/ulog/failure_state.hpp"
#include "shared/ulog/geofence_result.hpp"
#include "shared/ulog/rcac_status.hpp"
#include "shared/ulog/sensor_combined.hpp"
#include "shared/ulog/vehicle_angular_velocity.hpp"
#include "shared/ulog/vehicle_attitude.hpp"
#include "shared/ulog/vehicle_attitude_setpoint.hpp"
#include "shared/ulog/vehicle_global_position.hpp"
#include "shared/ulog/vehicle_gps_position.hpp"
#include "shared/ulog/vehicle_local_position.hpp"
#include "shared/ulog/vehicle_rates_setpoint.hpp"
#include "shared/ulog/vehicle_status.hpp"

namespace fc::ulog {

/// The formats of every testbed topic, written at the start of each flight log.
inline constexpr std::array<std::string_view, 16> kTestbedFormats{VehicleAttitude::kFormat,
                                                                  VehicleAngularVelocity::kFormat,
                                                                  VehicleAttitudeSetpoint::kFormat,
                                                                  VehicleRatesSetpoint::kFormat,
                                                                  VehicleLocalPosition::kFormat,
                                                                  VehicleGlobalPosition::kFormat,
                                                                  VehicleGpsPosition::kFormat,
                                                                  VehicleStatus::kFormat,
                                                                  Airspeed::kFormat,
                                                                  SensorCombined::kFormat,
                                                                  ActuatorOutputs::kFormat,
                                                                  ActuatorNormalised::kFormat,
                                                                  FailureState::kFormat,
                                                                  RcacStatus::kFormat,
                                                                  EstimatorStatus::kFormat,
                                                                  GeofenceResult::kFormat};

}  // namespace fc::ulog
