// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <string_view>

#include "shared/ulog/actuator_outputs.hpp"
#include "shared/ulog/airspeed.hpp"
#include "shared/ulog/failure_state.hpp"
#include "shared/ulog/rcac_status.hpp"
#include "shared/ulog/vehicle_attitude.hpp"
#include "shared/ulog/vehicle_attitude_setpoint.hpp"
#include "shared/ulog/vehicle_local_position.hpp"

namespace fc::ulog {

/// The formats of every testbed topic, written at the start of each flight log.
inline constexpr std::array<std::string_view, 7> kTestbedFormats{VehicleAttitude::kFormat,
                                                                 VehicleAttitudeSetpoint::kFormat,
                                                                 VehicleLocalPosition::kFormat,
                                                                 ActuatorOutputs::kFormat,
                                                                 FailureState::kFormat,
                                                                 RcacStatus::kFormat,
                                                                 Airspeed::kFormat};

}  // namespace fc::ulog
