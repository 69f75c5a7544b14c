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
  /// IMU 0, the primary (a Pixhawk 4's ICM-20689): a sample every tick. The estimator's
  /// prediction step takes the voted IMU (fw::ImuSelection): this one while it is healthy.
  fc::ImuSample imu;
  /// IMU 1 (the ICM-20602), time_us 0 when the board has no second IMU (HIL sends one IMU); a
  /// sample is new when its time_us differs from the last one's.
  fc::ImuSample imu1;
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

/// Pushes the fresh samples into the estimator and runs its tick on `imu` (the voted IMU).
void feed(fc::Ekf& ekf, const SensorInput& in, const fc::ImuSample& imu);

/// The controllers' input from the estimate: attitude, bias-corrected rates and specific force,
/// velocity, position from the estimator; airspeed and `landed` from the drivers.
fc::VehicleState estimated_state(const fc::EkfOutput& e, const SensorInput& in);

}  // namespace fw
