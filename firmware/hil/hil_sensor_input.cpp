// SPDX-License-Identifier: MIT
#include "firmware/hil/hil_sensor_input.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fw {
namespace {

namespace mav = fc::mavlink;

constexpr float kHpaToPa = 100.0F;
constexpr float kCmToM = 0.01F;
// The ISA troposphere, as PX4's sensors module inverts it (QNH SENS_BARO_QNH 1013.25 hPa).
constexpr float kSeaLevelPressurePa = 101325.0F;
constexpr float kSeaLevelTemperatureK = 288.15F;
constexpr float kLapseRateKPerM = 0.0065F;
constexpr float kGasConstant = 287.053F;  ///< J/(kg K), dry air
constexpr float kGravity = 9.80665F;
constexpr float kSeaLevelDensity = 1.225F;  ///< kg/m^3: indicated airspeed's
constexpr float kCelsiusToKelvin = 273.15F;

bool has(std::uint32_t fields, std::uint32_t bits) {
  return (fields & bits) == bits;
}
bool within(float v, float limit) {
  return std::fabs(v) <= limit;
}

}  // namespace

HilReject check_hil_sensor(const mav::HilSensor& m) {
  const std::array<float, 13> v{
      m.xacc, m.yacc, m.zacc,         m.xgyro,         m.ygyro,        m.zgyro,      m.xmag,
      m.ymag, m.zmag, m.abs_pressure, m.diff_pressure, m.pressure_alt, m.temperature};
  if (!std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); })) {
    return HilReject::NonFinite;
  }
  // The IMU sample drives the step (the estimator's prediction): without it there is none.
  if (!has(m.fields_updated, hil_field::kAccel | hil_field::kGyro)) return HilReject::NoImu;
  using L = HilSensorLimits;
  const std::uint32_t f = m.fields_updated;
  const bool ok =
      within(m.xacc, L::kAccelM_s2) && within(m.yacc, L::kAccelM_s2) &&
      within(m.zacc, L::kAccelM_s2) && within(m.xgyro, L::kGyroRad_s) &&
      within(m.ygyro, L::kGyroRad_s) && within(m.zgyro, L::kGyroRad_s) &&
      (!has(f, hil_field::kMag) || (within(m.xmag, L::kMagGauss) && within(m.ymag, L::kMagGauss) &&
                                    within(m.zmag, L::kMagGauss))) &&
      (!has(f, hil_field::kAbsPressure) ||
       (m.abs_pressure >= L::kAbsPressureMinHpa && m.abs_pressure <= L::kAbsPressureMaxHpa)) &&
      (!has(f, hil_field::kDiffPressure) || within(m.diff_pressure, L::kDiffPressureHpa)) &&
      (!has(f, hil_field::kTemperature) ||
       (m.temperature >= L::kTemperatureMinC && m.temperature <= L::kTemperatureMaxC));
  return ok ? HilReject::None : HilReject::OutOfRange;
}

HilReject check_hil_gps(const mav::HilGps& m) {
  constexpr std::uint8_t kMaxFixType = 8;  // GPS_FIX_TYPE_PPP
  if (std::abs(m.lat) > 900'000'000 || std::abs(m.lon) > 1'800'000'000 ||
      m.fix_type > kMaxFixType) {
    return HilReject::OutOfRange;
  }
  return HilReject::None;
}

bool hil_gps_usable(const mav::HilGps& m) {
  using R = HilGpsRequirements;
  // 65535 (unknown) for eph/epv and 255 (unknown) satellites fail the requirements.
  return m.fix_type >= R::kMinFixType && m.satellites_visible >= R::kMinSatellites &&
         m.satellites_visible != 0xFF && m.eph <= R::kMaxEphCm && m.epv <= R::kMaxEpvCm;
}

SensorInput hil_sensor_input(const mav::HilSensor& m, float imu_dt_s, const mav::HilGps* new_gps,
                             const LocalProjection& origin, bool landed) {
  SensorInput in;
  const std::uint64_t t = m.time_usec;  // every sample arrives with the step
  in.imu.time_us = t;
  in.imu.dt_s = imu_dt_s;
  in.imu.gyro_rad_s = {m.xgyro, m.ygyro, m.zgyro};
  in.imu.accel_m_s2 = {m.xacc, m.yacc, m.zacc};

  in.mag_fresh = has(m.fields_updated, hil_field::kMag);
  in.mag = {t, Eigen::Vector3f(m.xmag, m.ymag, m.zmag)};

  const float p_pa = m.abs_pressure * kHpaToPa;
  in.baro_fresh = has(m.fields_updated, hil_field::kAbsPressure);
  const float alt_m =
      kSeaLevelTemperatureK / kLapseRateKPerM *
      (1.0F - std::pow(p_pa / kSeaLevelPressurePa, kGasConstant * kLapseRateKPerM / kGravity));
  in.baro = {t, alt_m};

  // The pitot: a negative differential pressure (noise at rest) reads as no airspeed.
  const float dp_pa = std::max(m.diff_pressure * kHpaToPa, 0.0F);
  const float density = p_pa / (kGasConstant * (m.temperature + kCelsiusToKelvin));
  in.airspeed_ias_m_s = std::sqrt(2.0F * dp_pa / kSeaLevelDensity);
  in.airspeed = {t, std::sqrt(2.0F * dp_pa / density)};
  in.airspeed_valid = std::isfinite(in.airspeed_ias_m_s) && std::isfinite(in.airspeed.tas_m_s);
  in.airspeed_fresh = in.airspeed_valid && has(m.fields_updated, hil_field::kDiffPressure);

  if (new_gps != nullptr && origin.has_origin()) {
    const mav::HilGps& g = *new_gps;
    in.gps_fresh = true;
    in.gps.time_us = t;
    in.gps.pos_ned_m = origin.to_ned({g.lat, g.lon, g.alt});
    in.gps.vel_ned_m_s = Eigen::Vector3f(static_cast<float>(g.vn), static_cast<float>(g.ve),
                                         static_cast<float>(g.vd)) *
                         kCmToM;
  }
  in.landed = landed;
  return in;
}

}  // namespace fw
