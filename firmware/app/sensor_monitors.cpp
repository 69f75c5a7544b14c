// SPDX-License-Identifier: MIT
#include "firmware/app/sensor_monitors.hpp"

#include <cmath>
#include <limits>
#include <span>

#include "shared/core/saturating.hpp"

namespace fw {

void SensorMonitors::update(std::uint64_t now_us, const SensorInput& in, const fc::EkfOutput& e,
                            const fc::ekf::State& x, const fc::EkfStatus& s,
                            const ImuSelection& imus) {
  const std::uint32_t dt_us =
      fc::saturate_span_us(started_ && now_us > last_us_ ? now_us - last_us_ : 0U);
  started_ = true;
  last_us_ = now_us;

  if (in.gps_fresh) {
    gps_seen_ = true;
    gps_failed_ = false;
    last_gps_us_ = now_us;
    gps_height_m_ = -in.gps.pos_ned_m.z();
  } else if (gps_seen_) {
    const std::uint64_t silent = now_us - last_gps_us_;
    if (silent >= kGpsNoAidUs && faults_.gps_dead_reckoning_us == 0) {
      faults_.gps_dead_reckoning_us = now_us;
    }
    if (silent >= std::uint64_t{kGpsNoAidUs} + kPosFailsafeDelayUs && !gps_failed_) {
      gps_failed_ = true;
      if (faults_.gps_lost_us == 0) faults_.gps_lost_us = now_us;
    }
  }
  if (in.landed) return;  // nothing moves against a stuck value on the ground
  update_gate_checks(now_us, dt_us, s);
  update_baro_drift(now_us, in);

  const float ground_speed = std::hypot(e.vel_ned.x(), e.vel_ned.y());
  const float ias =
      in.airspeed_valid ? in.airspeed_ias_m_s : std::numeric_limits<float>::quiet_NaN();
  if (!airspeed_.use_inhibit() && airspeed_.update(dt_us, ias, ground_speed, s.tas_test_ratio)) {
    faults_.airspeed_us = now_us;
    faults_.airspeed = airspeed_.fault();
  }
  const float gps_height =
      gps_seen_ && !gps_failed_ ? gps_height_m_ : std::numeric_limits<float>::quiet_NaN();
  if (!baro_.stuck() && baro_.update(dt_us, in.baro.alt_m, gps_height)) {
    faults_.baro_stuck_us = now_us;
  }
  update_imu(now_us, dt_us, imus, x, s);
}

void SensorMonitors::on_imu_bias_reset() {
  if (!gyro_bias_.shifted()) gyro_bias_.reset();
  if (!accel_bias_.shifted()) accel_bias_.reset();
}

void SensorMonitors::update_gate_checks(std::uint64_t now_us, std::uint32_t dt_us,
                                        const fc::EkfStatus& s) {
  if (!gps_pos_.failed() && gps_pos_.update(dt_us, s.gps_pos.fused, s.gps_pos.rejected)) {
    faults_.gps_pos_rejected_us = now_us;
  }
  if (!mag_.failed() && mag_.update(dt_us, s.mag.fused, s.mag.rejected)) {
    faults_.mag_rejected_us = now_us;
  }
  // The first check in the air takes the count the flight had; a later increase is a reset.
  if (!checked_in_air_) pos_resets_ = s.pos_reset_count;
  checked_in_air_ = true;
  if (s.pos_reset_count != pos_resets_ && faults_.gps_pos_reset_us == 0) {
    faults_.gps_pos_reset_us = now_us;
  }
  pos_resets_ = s.pos_reset_count;
}

void SensorMonitors::update_baro_drift(std::uint64_t now_us, const SensorInput& in) {
  if (!in.gps_fresh || baro_drift_.failed()) return;
  const std::uint32_t dt_us =
      fc::saturate_span_us(last_baro_drift_us_ != 0 ? now_us - last_baro_drift_us_ : 0U);
  last_baro_drift_us_ = now_us;
  if (baro_drift_.update(dt_us, in.baro.alt_m, -in.gps.pos_ned_m.z())) {
    faults_.baro_drift_us = now_us;
  }
}

void SensorMonitors::update_imu(std::uint64_t now_us, std::uint32_t dt_us, const ImuSelection& imus,
                                const fc::ekf::State& x, const fc::EkfStatus& s) {
  const auto view = [](const Eigen::Vector3f& v) { return std::span<const float, 3>(v.data(), 3); };
  const auto stale = [](const fc::SensorVoter& v) {
    for (std::size_t k = 0; k < fc::SensorVoter::kMaxSensors; ++k) {
      if ((v.faults(k) & fc::voter_fault::kStale) != 0U) return true;
    }
    return false;
  };
  if (faults_.gyro_stuck_us == 0 && stale(imus.gyro())) faults_.gyro_stuck_us = now_us;
  if (faults_.accel_stuck_us == 0 && stale(imus.accel())) faults_.accel_stuck_us = now_us;
  // A re-initialised filter starts its biases again: so do the references.
  if (s.filter_reset_count != imu_filter_resets_) {
    imu_filter_resets_ = s.filter_reset_count;
    if (!gyro_bias_.shifted()) gyro_bias_.reset();
    if (!accel_bias_.shifted()) accel_bias_.reset();
  }
  if (!gyro_bias_.shifted() && gyro_bias_.update(dt_us, view(x.gyro_bias_rad_s))) {
    faults_.gyro_bias_us = now_us;
  }
  if (!accel_bias_.shifted() && accel_bias_.update(dt_us, view(x.accel_bias_m_s2))) {
    accel_shift_us_ = now_us;
  }
  if (accel_shift_us_ != 0 && faults_.accel_bias_us == 0 && faults_.gyro_bias_us == 0 &&
      now_us - accel_shift_us_ >= kAccelBiasConfirmUs) {
    faults_.accel_bias_us = now_us;
  }
}

}  // namespace fw
