// SPDX-License-Identifier: MIT
#pragma once
// The sensor failure injection point: between the sensor drivers (or the HIL sensor decode) and
// the onboard estimator, so that SITL, a HIL flight in sensor mode and the board are attacked by
// the same code in the same place.
#include "firmware/app/sensor_input.hpp"
#include "shared/failure/sensor_failure_injector.hpp"

namespace fw {

/// Applies the injector's current sensor mask (fc::SensorInjector::update ran this tick) to one
/// tick's samples: a lost GPS fix drops the fresh GPS sample; a GPS jump moves its position; the
/// pitot's effect acts on the true airspeed and scales the indicated one with it (the pressure
/// both come from); baro, magnetometer and the IMU's gyro and accelerometer take their effects.
/// Every tick, on the fresh sample or the driver's held one alike, so that a held sample shows
/// the fault too; a stuck sensor holds its first sample after onset.
void inject_sensor_failures(fc::SensorInjector& injector, SensorInput& in);

}  // namespace fw
