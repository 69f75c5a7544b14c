// SPDX-License-Identifier: MIT
#pragma once
// The simulator's sensor stream as the estimator's input: what a flight application's sensor
// drivers do on a board (pressure to true airspeed, double to float, arrival stamps).
#include "shared/estimation/ekf.hpp"
#include "sim/physics/sensor_suite.hpp"

namespace sim::sitl {

/// EKF2's defaults, with what an integrator sets for this simulator's sensors: its GPS latency
/// (EKF2_GPS_DELAY), an airspeed sensor without latency (EKF2_ASP_DELAY 0), and the declination
/// of its earth field (EKF2_MAG_DECL, the world magnetic model's value at home).
fc::EkfConfig ekf_config_for(const SensorSuite::Config& sensors);

/// True airspeed from the pitot's differential pressure and the static pressure and temperature
/// (ideal gas), m/s; 0 for a non-positive differential pressure.
double true_airspeed_m_s(double diff_pressure_pa, double static_pressure_pa, double temperature_c);

/// Pushes the samples that are fresh in `s` and runs the estimator's tick on its IMU sample.
/// `dt_s` is the control period (the IMU sample's integration interval).
void feed(fc::Ekf& ekf, const SensorSample& s, double dt_s);

}  // namespace sim::sitl
