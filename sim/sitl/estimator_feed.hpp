// SPDX-License-Identifier: MIT
#pragma once
// The simulator's sensor stream as the flight application's sensor input: what a board's sensor
// drivers do (pressure to airspeed, double to float, arrival stamps), and the estimator settings
// an integrator chooses for these sensors. The estimator itself runs in fw::FlightApp.
#include "firmware/app/sensor_input.hpp"
#include "shared/estimation/ekf_config.hpp"
#include "sim/physics/sensor_suite.hpp"

namespace sim::sitl {

/// EKF2's defaults, with what an integrator sets for this simulator's sensors: its GPS latency
/// (EKF2_GPS_DELAY), an airspeed sensor without latency (EKF2_ASP_DELAY 0), and the declination
/// of its earth field (EKF2_MAG_DECL, the world magnetic model's value at home).
fc::EkfConfig ekf_config_for(const SensorSuite::Config& sensors);

/// True airspeed from the pitot's differential pressure and the static pressure and temperature
/// (ideal gas), m/s; 0 for a non-positive differential pressure.
double true_airspeed_m_s(double diff_pressure_pa, double static_pressure_pa, double temperature_c);

/// One tick's samples as the drivers deliver them: both IMUs' samples integrated over `dt_s` (the
/// control period), the fresh GPS, baro, magnetometer and pitot samples, the pitot's indicated
/// (sea-level density) and true (the baro's density) airspeed computed once, and `landed`.
fw::SensorInput sensor_input(const SensorSample& s, double dt_s, bool landed);

}  // namespace sim::sitl
