// SPDX-License-Identifier: MIT
#pragma once
// The estimator's parameters. Names and defaults are PX4 v1.10's EKF2_* parameters (the
// fixed-wing defaults where rc.fw_defaults changes them); the sensor delays default to EKF2's and
// are set by the integrator to the receiver's real latency.
#include <cstdint>

namespace fc {

struct EkfConfig {
  // Sensor delays (EKF2_*_DELAY): the time of validity is the arrival stamp minus these, us.
  std::uint32_t gps_delay_us = 110'000;       ///< EKF2_GPS_DELAY
  std::uint32_t baro_delay_us = 0;            ///< EKF2_BARO_DELAY
  std::uint32_t mag_delay_us = 0;             ///< EKF2_MAG_DELAY
  std::uint32_t airspeed_delay_us = 100'000;  ///< EKF2_ASP_DELAY

  // Process noise.
  float gyro_noise_rad_s = 0.015F;       ///< EKF2_GYR_NOISE
  float accel_noise_m_s2 = 0.35F;        ///< EKF2_ACC_NOISE
  float gyro_bias_noise_rad_s2 = 1e-3F;  ///< EKF2_GYR_B_NOISE
  /// EKF2_ACC_B_NOISE, applied per 8 ms filter step as (dt·σ)² as EKF2 does, so its random-walk
  /// density is σ·√(8 ms). Set to cover the simulated IMU's accelerometer bias random walk
  /// (6e-3 m/s³/√Hz, sim/physics/sensor_suite.hpp): 6e-3 / √0.008 s. EKF2's 3e-3 gives 2.7e-4
  /// m/s³/√Hz, a twentieth of it, and leaves the filter overconfident in height (README.md,
  /// consistency).
  float accel_bias_noise_m_s3 = 0.067F;
  float mag_earth_noise_gauss_s = 1e-3F;  ///< EKF2_MAG_E_NOISE
  float mag_body_noise_gauss_s = 1e-4F;   ///< EKF2_MAG_B_NOISE
  float wind_noise_m_s2 = 0.1F;           ///< EKF2_WIND_NOISE

  // Measurement noise (one sigma).
  float gps_pos_noise_m = 0.5F;            ///< EKF2_GPS_P_NOISE
  float gps_vel_noise_m_s = 0.5F;          ///< EKF2_GPS_V_NOISE
  float baro_noise_m = 2.0F;               ///< EKF2_BARO_NOISE
  float mag_noise_gauss = 0.05F;           ///< EKF2_MAG_NOISE
  float eas_noise_m_s = 1.4F;              ///< EKF2_EAS_NOISE
  float mag_declination_noise_rad = 0.5F;  ///< EKF2's declination pseudo-measurement, in flight
  /// EKF2_BETA_NOISE, rad (EKF2 uses the number as a variance; here it is a sigma like the rest).
  float beta_noise_rad = 0.3F;

  // Innovation consistency gates, in standard deviations (EKF2_*_GATE).
  float gps_pos_gate = 5.0F;  ///< EKF2_GPS_P_GATE
  float gps_vel_gate = 5.0F;  ///< EKF2_GPS_V_GATE
  float baro_gate = 5.0F;     ///< EKF2_BARO_GATE
  float mag_gate = 3.0F;      ///< EKF2_MAG_GATE
  float tas_gate = 3.0F;      ///< EKF2_TAS_GATE
  float beta_gate = 5.0F;     ///< EKF2_BETA_GATE

  /// Synthetic sideslip fusion (EKF2_FUSE_BETA, 1 in the fixed-wing defaults): a sideslip of zero
  /// fused every 150 ms in the air while the air-relative speed exceeds 7 m/s (EKF2's).
  bool fuse_beta = true;

  // Initial uncertainty (EKF2_*_INIT) and the tilt-alignment threshold.
  float angle_error_init_rad = 0.1F;  ///< EKF2_ANGERR_INIT (roll, pitch)
  float heading_noise_rad = 0.3F;     ///< EKF2_HEAD_NOISE (initial yaw sigma)
  float gyro_bias_init_rad_s = 0.1F;  ///< EKF2_GBIAS_INIT (a re-initialisation in the air)
  /// Gyro-bias sigma after a ground alignment, where the bias starts at the gyro's average over
  /// the alignment (a vehicle on the ground does not rotate, even while it rolls forward), rad/s.
  float align_gyro_bias_sigma_rad_s = 0.01F;
  float accel_bias_init_m_s2 = 0.2F;  ///< EKF2_ABIAS_INIT

  /// Airspeed is fused above this true airspeed (EKF2_ARSP_THR, fixed-wing default), m/s.
  float airspeed_threshold_m_s = 8.0F;
  /// Magnetic declination at the origin (EKF2_MAG_DECL; the world magnetic model's value), rad.
  float mag_declination_rad = 0.0F;
  /// Output predictor time constants (EKF2_TAU_VEL, EKF2_TAU_POS), s.
  float tau_vel_s = 0.25F;
  float tau_pos_s = 0.25F;

  /// Ground alignment: IMU time averaged at rest before the filter starts, us (short, so that GPS
  /// velocity corrects the tilt a ground roll puts into the average before a launch).
  std::uint32_t align_time_us = 100'000;
  /// GPS refused this long (position and velocity; or position alone for twice this) resets
  /// velocity and position to it, us (EKF2: 7 s).
  std::uint32_t gps_reset_timeout_us = 7'000'000;
  /// No height fusion for this long resets the height, to GPS (which becomes the height source)
  /// or to the barometer, us (EKF2's controlHeightSensorTimeouts: 5 s).
  std::uint32_t hgt_reset_timeout_us = 5'000'000;
};

/// Why a configuration is refused (None = accepted).
enum class EkfConfigError : std::uint8_t {
  None,
  DelayTooLong,      ///< a sensor delay beyond the buffer horizon (kEkfMaxDelayUs)
  NoiseNotPositive,  ///< a noise or an initial sigma that is not finite and > 0
  GateNotPositive,   ///< a gate that is not finite and > 0
  BadThreshold,      ///< airspeed threshold, declination or a time constant out of range
  BadTiming,         ///< align or reset time of zero
};

/// The longest sensor delay the fixed-size buffers hold, us.
inline constexpr std::uint32_t kEkfMaxDelayUs = 200'000;

EkfConfigError check(const EkfConfig& c);
/// The field (or group of fields) a refusal names, for the integrator's error message.
const char* to_string(EkfConfigError e);

}  // namespace fc
