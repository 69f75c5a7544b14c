// SPDX-License-Identifier: MIT
#include "firmware/app/sensor_failure_input.hpp"

#include <span>

namespace fw {
namespace {

std::span<float, 3> axes(Eigen::Vector3f& v) {
  return std::span<float, 3>(v.data(), 3);
}

}  // namespace

void inject_sensor_failures(fc::SensorInjector& injector, SensorInput& in) {
  if (injector.mask() == 0U) return;
  if (!injector.gps(axes(in.gps.pos_ned_m))) in.gps_fresh = false;
  if (in.airspeed_valid) {
    const float tas = in.airspeed.tas_m_s;
    injector.airspeed(in.airspeed.tas_m_s);
    // One differential pressure gives both airspeeds: IAS follows TAS at this tick's density.
    if (tas > 0.0F) in.airspeed_ias_m_s *= in.airspeed.tas_m_s / tas;
  }
  // Every tick, fresh or held: whoever reads a held sample (the sensor checks) sees the fault too.
  injector.baro(in.baro.alt_m);
  injector.mag(axes(in.mag.field_gauss));
  injector.gyro(axes(in.imu.gyro_rad_s));
  injector.accel(axes(in.imu.accel_m_s2));
}

}  // namespace fw
