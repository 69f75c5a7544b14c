// SPDX-License-Identifier: MIT
#pragma once
// What the flight application takes when it estimates onboard: one base tick's sensor samples as
// the board's drivers deliver them (PX4's sensor_combined, vehicle_gps_position, vehicle_air_data,
// vehicle_magnetometer and airspeed), and what it makes of them.
#include <cstdint>

#include "shared/core/vehicle_state.hpp"
#include "shared/estimation/ekf.hpp"

namespace fw {

struct SensorInput {
  fc::ImuSample imu;  ///< every tick: the estimator's prediction step
  fc::GpsSample gps;
  bool gps_fresh = false;  ///< a new GPS sample arrived this tick
  fc::BaroSample baro;
  bool baro_fresh = false;
  fc::MagSample mag;
  bool mag_fresh = false;
  /// The pitot driver's latest sample (held between samples): true airspeed (fused by the
  /// estimator when fresh) and indicated airspeed (the controllers' scaling), m/s.
  fc::AirspeedSample airspeed;
  float airspeed_ias_m_s = 0.0F;
  bool airspeed_valid = false;  ///< the driver has a sample and both airspeeds are finite
  bool airspeed_fresh = false;  ///< a new pitot sample arrived this tick
  bool landed = false;          ///< the land detector's verdict
};

/// Pushes the fresh samples into the estimator and runs its tick on the IMU sample.
void feed(fc::Ekf& ekf, const SensorInput& in);

/// The controllers' input from the estimate: attitude, bias-corrected rates and specific force,
/// velocity, position from the estimator; airspeed and `landed` from the drivers.
fc::VehicleState estimated_state(const fc::EkfOutput& e, const SensorInput& in);

}  // namespace fw
