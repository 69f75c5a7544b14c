// SPDX-License-Identifier: MIT
#pragma once
// PX4's HIL sensor set (HIL_SENSOR, HIL_GPS) as the flight application's sensor input, as PX4
// v1.10's HITL receiver and sensor modules make of it: acc m/s^2, gyro rad/s and mag gauss (body
// FRD) as they are; abs_pressure hPa to the ISA pressure altitude (the sensors module's, QNH
// 1013.25 hPa); diff_pressure hPa to indicated airspeed (sea-level density) and true airspeed
// (the density of abs_pressure and temperature); HIL_GPS degE7 / mm about the local origin (the
// first good fix), vn/ve/vd cm/s. Every field carries its sensor's latest sample; fields_updated
// says which are new this step, and only those are fresh for the estimator (HIL_GPS: the message
// is new). pressure_alt is not used (PX4 v1.10 does not either).
// Validate, then convert: a message with a non-finite field, an updated field outside its
// sensor's range or no new IMU sample is refused whole; a GPS fix below EKF2's quality
// requirements is kept and not fused.
#include <cstdint>

#include "firmware/app/sensor_input.hpp"
#include "firmware/hil/local_projection.hpp"
#include "shared/core/angle_units.hpp"
#include "shared/mavlink/hil_gps.hpp"
#include "shared/mavlink/hil_sensor.hpp"

namespace fw {

/// Why a message was turned down (for tests and logs).
enum class HilReject : std::uint8_t { None, NonFinite, BadQuaternion, OutOfRange, Stale, NoImu };

/// HIL_SENSOR.fields_updated bits (MAVLink HIL_SENSOR_UPDATED_FLAGS).
namespace hil_field {
inline constexpr std::uint32_t kAccel = 0x007;  ///< xacc, yacc, zacc
inline constexpr std::uint32_t kGyro = 0x038;   ///< xgyro, ygyro, zgyro
inline constexpr std::uint32_t kMag = 0x1C0;    ///< xmag, ymag, zmag
inline constexpr std::uint32_t kAbsPressure = 0x200;
inline constexpr std::uint32_t kDiffPressure = 0x400;
inline constexpr std::uint32_t kPressureAlt = 0x800;
inline constexpr std::uint32_t kTemperature = 0x1000;
}  // namespace hil_field

/// Full scales of a Pixhawk 4's sensors (ICM-20689 +-16 g and +-2000 deg/s, IST8310 +-16 gauss,
/// MS5611 10..1200 hPa and -40..85 degC, MS4525DO 1 psi): an updated value beyond them is not a
/// sensor reading.
struct HilSensorLimits {
  static constexpr float kAccelM_s2 = 16.0F * 9.80665F;
  static constexpr float kGyroRad_s = 2000.0F * fc::kDegToRad<float>;
  static constexpr float kMagGauss = 16.0F;
  static constexpr float kAbsPressureMinHpa = 10.0F;
  static constexpr float kAbsPressureMaxHpa = 1200.0F;
  static constexpr float kDiffPressureHpa = 68.95F;
  static constexpr float kTemperatureMinC = -40.0F;
  static constexpr float kTemperatureMaxC = 85.0F;
};

/// EKF2's GPS quality requirements, PX4 v1.10 defaults: a 3-D fix (fix_type 3 or better),
/// EKF2_REQ_NSATS 6, EKF2_REQ_EPH 3 m, EKF2_REQ_EPV 5 m.
struct HilGpsRequirements {
  static constexpr std::uint8_t kMinFixType = 3;
  static constexpr std::uint8_t kMinSatellites = 6;
  static constexpr std::uint16_t kMaxEphCm = 300;
  static constexpr std::uint16_t kMaxEpvCm = 500;
};

/// Non-finite field, an updated field out of range, or no new accelerometer and gyro sample.
HilReject check_hil_sensor(const fc::mavlink::HilSensor& m);
/// Latitude or longitude out of range, or a fix type MAVLink does not define.
HilReject check_hil_gps(const fc::mavlink::HilGps& m);
/// A fix the estimator may fuse (HilGpsRequirements); `m` passed check_hil_gps().
bool hil_gps_usable(const fc::mavlink::HilGps& m);

/// The sensor input of one step from `m` (passed check_hil_sensor()): the IMU sample over
/// `imu_dt_s`, the sensors fields_updated names as fresh, `new_gps` (a usable fix received since
/// the last step, or null) about `origin`'s home (which must be set), and the land detector's
/// `landed`.
SensorInput hil_sensor_input(const fc::mavlink::HilSensor& m, float imu_dt_s,
                             const fc::mavlink::HilGps* new_gps, const LocalProjection& origin,
                             bool landed);

}  // namespace fw
