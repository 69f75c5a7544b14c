// SPDX-License-Identifier: MIT
#include "firmware/app/sensor_input.hpp"

namespace fw {

void feed(fc::Ekf& ekf, const SensorInput& in, const fc::ImuSample& imu) {
  if (in.gps_fresh) ekf.push_gps(in.gps);
  if (in.baro_fresh) ekf.push_baro(in.baro);
  if (in.mag_fresh) ekf.push_mag(in.mag);
  if (in.airspeed_fresh) ekf.push_airspeed(in.airspeed);
  ekf.update(imu);
}

fc::VehicleState estimated_state(const fc::EkfOutput& e, const SensorInput& in) {
  fc::VehicleState v;
  v.time_us = e.time_us;
  v.q_nb = e.q_nb;
  v.rates_b = e.rates_b;
  v.pos_ned = e.pos_ned;
  v.vel_ned = e.vel_ned;
  v.accel_b = e.accel_b;
  v.airspeed_ias = in.airspeed_ias_m_s;
  v.airspeed_tas = in.airspeed.tas_m_s;
  v.airspeed_valid = in.airspeed_valid;
  v.landed = in.landed;
  return v;
}

}  // namespace fw
