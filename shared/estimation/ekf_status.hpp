// SPDX-License-Identifier: MIT
#pragma once
// What the estimator reports, named after PX4 v1.10's estimator_status: the control mode (which
// sensors are fused), innovation test ratios (sqrt(innov^2 / (gate^2 S)), 1.0 = at the gate),
// the innovation check and filter fault bits, and counters of fused, rejected and non-finite
// samples and of resets.
#include <cstdint>

namespace fc {

/// estimator_status.innovation_check_flags bits (EKF2's).
enum class InnovationCheck : std::uint16_t {
  Vel = 1U << 0,
  PosNe = 1U << 1,
  PosD = 1U << 2,
  MagX = 1U << 3,
  MagY = 1U << 4,
  MagZ = 1U << 5,
  Airspeed = 1U << 7,
  Sideslip = 1U << 8,
};

/// estimator_status.filter_fault_flags bits (EKF2's): a fusion that met a non-positive innovation
/// variance or left the covariance unhealthy.
enum class FilterFault : std::uint16_t {
  MagX = 1U << 0,
  MagY = 1U << 1,
  MagZ = 1U << 2,
  Declination = 1U << 4,
  Airspeed = 1U << 5,
  Sideslip = 1U << 6,
  VelN = 1U << 9,
  VelE = 1U << 10,
  VelD = 1U << 11,
  PosN = 1U << 12,
  PosE = 1U << 13,
  PosD = 1U << 14,
  Covariance = 1U << 15,  ///< a covariance diagonal not finite and > 0, or a non-finite state
};

/// The fusion groups the scheduler gives a tick to (at most one per tick).
/// The fusion groups, one per fusion tick: GPS velocity (3 axes), GPS position (north, east), the
/// magnetometer's x and y axes (with the gate of all three), its z axis and the declination, and
/// the air data (barometer, airspeed and the sideslip that rides on it).
enum class FusionGroup : std::uint8_t { None, GpsVel, GpsPos, Mag, MagZ, AirData };

/// Counters of one sensor's samples.
struct SensorCounters {
  std::uint32_t fused = 0;       ///< samples fused
  std::uint32_t rejected = 0;    ///< samples refused by the innovation gate
  std::uint32_t non_finite = 0;  ///< NaN, infinity or out of range: dropped on arrival
};

struct EkfStatus {
  // control_mode_flags (EKF2's names; control_mode_flags() packs them at EKF2's bit positions).
  bool tilt_align = false;  ///< roll and pitch aligned
  bool yaw_align = false;   ///< heading aligned
  bool gps = false;         ///< GPS position and velocity aiding
  bool mag_3d = false;      ///< 3-axis magnetometer fusion
  bool mag_dec = false;     ///< declination fusion
  bool wind = false;        ///< wind states estimated
  bool baro_hgt = false;    ///< height from the barometer
  bool gps_hgt = false;     ///< height from GPS (after the barometer's height timeout)
  bool fuse_aspd = false;   ///< airspeed fused in the last second
  bool fuse_beta = false;   ///< synthetic sideslip fused
  std::uint32_t control_mode_flags() const {
    return (tilt_align ? 1U << 0 : 0U) | (yaw_align ? 1U << 1 : 0U) | (gps ? 1U << 2 : 0U) |
           (mag_3d ? 1U << 5 : 0U) | (mag_dec ? 1U << 6 : 0U) | (wind ? 1U << 8 : 0U) |
           (baro_hgt ? 1U << 9 : 0U) | (gps_hgt ? 1U << 11 : 0U) | (fuse_beta ? 1U << 15 : 0U) |
           (1U << 17) /* fixed_wing */ | (fuse_aspd ? 1U << 19 : 0U);
  }

  float vel_test_ratio = 0.0F;
  float pos_test_ratio = 0.0F;
  float hgt_test_ratio = 0.0F;  ///< of the height source in use (baro or GPS)
  float mag_test_ratio = 0.0F;
  float tas_test_ratio = 0.0F;
  float beta_test_ratio = 0.0F;
  std::uint16_t innovation_check_flags = 0;  ///< InnovationCheck bits of the last samples
  std::uint16_t filter_fault_flags = 0;      ///< FilterFault bits, sticky until the next reset

  SensorCounters imu, gps_vel, gps_pos, baro, mag, airspeed;
  SensorCounters sideslip;            ///< synthetic (no sample arrives, so non_finite stays 0)
  SensorCounters gps_height;          ///< GPS height samples while it is the height source
  std::uint32_t vel_reset_count = 0;  ///< velocity reset to GPS (persistent rejection)
  std::uint32_t pos_reset_count = 0;  ///< position reset to GPS (persistent rejection)
  std::uint32_t hgt_reset_count = 0;  ///< height reset to its source (baro or GPS)
  /// Height source changes (baro to GPS and back) and the delayed-horizon time of the last, us
  /// (0 = never).
  std::uint32_t hgt_source_switch_count = 0;
  std::uint64_t hgt_source_switch_us = 0;
  std::uint32_t filter_reset_count = 0;  ///< whole filter re-initialised from the sensors
  bool reset_from_sensors = false;       ///< the filter has been re-initialised at least once
  FusionGroup last_tick_fusion = FusionGroup::None;  ///< the group the last tick fused
  std::uint32_t fusion_deferred = 0;  ///< due samples left for a later tick (one group a tick)
};

}  // namespace fc
