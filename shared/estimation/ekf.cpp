// SPDX-License-Identifier: MIT
#include "shared/estimation/ekf.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fc {
namespace {

using ekf::kAccelBias;
using ekf::kGravity;
using ekf::kGyroBias;
using ekf::kMagBody;
using ekf::kMagEarth;
using ekf::kNumStates;
using ekf::kPos;
using ekf::kTheta;
using ekf::kVel;
using ekf::kWind;

/// EKF2's declination sigma for the first fusion after the field's covariance is reset, rad.
constexpr float kDeclinationInitSigmaRad = 0.02F;
constexpr std::uint64_t kBetaIntervalUs = 150'000;  ///< EKF2: sideslip every 150 ms
constexpr float kBetaMinAirspeedMs = 7.0F;          ///< EKF2: body-relative wind above 7 m/s
constexpr std::uint64_t kGpsLostUs = 10'000'000;    ///< EKF2: GPS aiding ends after 10 s without it
// EKF2's height-source rule (controlHeightSensorTimeouts, README.md): a sensor is fresh while its
// newest sample at the horizon is younger than twice its longest interval (EKF2's
// BARO_MAX_INTERVAL 200 ms, GPS_MAX_INTERVAL 500 ms); the IMU is blamed for 10 s after a bad
// vertical acceleration (BADACC_PROBATION), and 0.5 s of it continuously resets the height
// (bad_acc_reset_delay_us); the bad acceleration is a height and a vertical velocity innovation
// whose normalised product exceeds vert_innov_test_lim^2 = 3^2.
constexpr std::uint64_t kBaroFreshUs = 400'000;
constexpr std::uint64_t kGpsFreshUs = 1'000'000;
constexpr std::uint64_t kBadAccelProbationUs = 10'000'000;
constexpr std::uint64_t kBadAccelResetUs = 500'000;
constexpr float kVertInnovTestLim = 3.0F;
/// GPS height's sigma per EKF2_GPS_P_NOISE: EKF2 takes 1.5 x the receiver's vertical accuracy
/// limited below by EKF2_GPS_P_NOISE; a GpsSample carries no accuracy, so the lower limit stands
/// (SITL's receiver: 0.75 m, exactly this; README.md).
constexpr float kGpsHgtNoiseScale = 1.5F;

constexpr float sq(float x) {
  return x * x;
}

bool finite_positive(float x) {
  return std::isfinite(x) && x > 0.0F;
}

/// Roll and pitch from the specific force at rest, yaw from the tilt-compensated field.
Eigen::Quaternionf attitude_from(const Eigen::Vector3f& accel, const Eigen::Vector3f& mag,
                                 float declination_rad) {
  const Eigen::Vector3f f = accel.normalized();
  const float pitch = std::asin(std::clamp(f.x(), -1.0F, 1.0F));
  const float roll = std::atan2(-f.y(), -f.z());
  const Eigen::Quaternionf tilt = Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
                                  Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX());
  const Eigen::Vector3f m = tilt * mag;  // the field in a level frame at zero yaw
  const float yaw = std::atan2(-m.y(), m.x()) + declination_rad;
  return (Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) * tilt).normalized();
}

Eigen::Vector3f rotation_vector(Eigen::Quaternionf q) {
  if (q.w() < 0.0F) q.coeffs() = -q.coeffs();
  const float s = q.vec().norm();
  if (s < 1e-7F) return 2.0F * q.vec();
  return 2.0F * std::atan2(s, q.w()) / s * q.vec();
}

}  // namespace

EkfConfigError check(const EkfConfig& c) {
  if (std::max({c.gps_delay_us, c.baro_delay_us, c.mag_delay_us, c.airspeed_delay_us}) >
      kEkfMaxDelayUs)
    return EkfConfigError::DelayTooLong;
  for (float v :
       {c.gyro_noise_rad_s, c.accel_noise_m_s2, c.gyro_bias_noise_rad_s2, c.accel_bias_noise_m_s3,
        c.mag_earth_noise_gauss_s, c.mag_body_noise_gauss_s, c.wind_noise_m_s2, c.gps_pos_noise_m,
        c.gps_vel_noise_m_s, c.baro_noise_m, c.mag_noise_gauss, c.eas_noise_m_s,
        c.mag_declination_noise_rad, c.beta_noise_rad, c.angle_error_init_rad, c.heading_noise_rad,
        c.gyro_bias_init_rad_s, c.align_gyro_bias_sigma_rad_s, c.accel_bias_init_m_s2}) {
    if (!finite_positive(v)) return EkfConfigError::NoiseNotPositive;
  }
  for (float v :
       {c.gps_pos_gate, c.gps_vel_gate, c.baro_gate, c.mag_gate, c.tas_gate, c.beta_gate}) {
    if (!finite_positive(v)) return EkfConfigError::GateNotPositive;
  }
  if (!std::isfinite(c.airspeed_threshold_m_s) || c.airspeed_threshold_m_s < 1.0F ||
      !std::isfinite(c.mag_declination_rad) || std::fabs(c.mag_declination_rad) > 3.15F ||
      !finite_positive(c.tau_vel_s) || !finite_positive(c.tau_pos_s))
    return EkfConfigError::BadThreshold;
  if (c.align_time_us == 0 || c.gps_reset_timeout_us == 0 || c.hgt_reset_timeout_us == 0)
    return EkfConfigError::BadTiming;
  return EkfConfigError::None;
}

const char* to_string(EkfConfigError e) {
  switch (e) {
    case EkfConfigError::None:
      return "ok";
    case EkfConfigError::DelayTooLong:
      return "a sensor delay (EKF2_*_DELAY) exceeds 200 ms";
    case EkfConfigError::NoiseNotPositive:
      return "a noise or initial sigma is not finite and > 0";
    case EkfConfigError::GateNotPositive:
      return "an innovation gate is not finite and > 0";
    case EkfConfigError::BadThreshold:
      return "airspeed threshold < 1 m/s, declination beyond pi, or a time constant <= 0";
    case EkfConfigError::BadTiming:
      return "align time or reset timeout is zero";
  }
  return "unknown";
}

Ekf::Ekf(const EkfConfig& config) : cfg_(config), config_error_(check(config)) {
  horizon_us_ =
      std::max({cfg_.gps_delay_us, cfg_.baro_delay_us, cfg_.mag_delay_us, cfg_.airspeed_delay_us});
}

// Arrival: a sample with a NaN or an infinity is counted and dropped; the rest is queued at its
// time of validity.
void Ekf::push_gps(const GpsSample& s) {
  if (!s.pos_ned_m.allFinite() || !s.vel_ned_m_s.allFinite()) {
    ++status_.gps_pos.non_finite;
    ++status_.gps_vel.non_finite;
    return;
  }
  GpsSample q = s;
  q.time_us = s.time_us >= cfg_.gps_delay_us ? s.time_us - cfg_.gps_delay_us : 0;
  gps_queue_.push(q);
  last_gps_ = s;
  have_gps_ = true;
}

void Ekf::push_baro(const BaroSample& s) {
  if (!std::isfinite(s.alt_m)) {
    ++status_.baro.non_finite;
    return;
  }
  BaroSample q = s;
  q.time_us = s.time_us >= cfg_.baro_delay_us ? s.time_us - cfg_.baro_delay_us : 0;
  baro_queue_.push(q);
  last_baro_alt_m_ = s.alt_m;
  have_baro_ = true;
}

void Ekf::push_mag(const MagSample& s) {
  if (!s.field_gauss.allFinite() || s.field_gauss.squaredNorm() < 1e-6F) {
    ++status_.mag.non_finite;
    return;
  }
  MagSample q = s;
  q.time_us = s.time_us >= cfg_.mag_delay_us ? s.time_us - cfg_.mag_delay_us : 0;
  mag_queue_.push(q);
  last_mag_ = s.field_gauss;
  have_mag_ = true;
}

void Ekf::push_airspeed(const AirspeedSample& s) {
  if (!std::isfinite(s.tas_m_s) || s.tas_m_s < 0.0F) {
    ++status_.airspeed.non_finite;
    return;
  }
  AirspeedSample q = s;
  q.time_us = s.time_us >= cfg_.airspeed_delay_us ? s.time_us - cfg_.airspeed_delay_us : 0;
  airspeed_queue_.push(q);
  last_tas_m_s_ = s.tas_m_s;
}

void Ekf::update(const ImuSample& in) {
  if (config_error_ != EkfConfigError::None) return;
  ImuSample imu = in;
  const bool good = imu.gyro_rad_s.allFinite() && imu.accel_m_s2.allFinite() &&
                    std::isfinite(imu.dt_s) && imu.dt_s > 0.0F && imu.dt_s < 0.1F;
  if (!good) {
    // The tick still happens (the horizon stays on the clock): the last good sample stands in.
    ++status_.imu.non_finite;
    if (!have_imu_) return;
    imu.gyro_rad_s = last_imu_.gyro_rad_s;
    imu.accel_m_s2 = last_imu_.accel_m_s2;
    if (!(std::isfinite(imu.dt_s) && imu.dt_s > 0.0F && imu.dt_s < 0.1F)) imu.dt_s = last_imu_.dt_s;
  } else {
    ++status_.imu.fused;
  }
  last_imu_ = imu;
  have_imu_ = true;
  accel_filtered_ += 0.1F * (imu.accel_m_s2 - accel_filtered_);

  status_.last_tick_fusion = FusionGroup::None;
  if (!aligned_) {
    align(imu);
    return;
  }

  // Accelerometer-bias learning pauses under violent motion (EKF2: |w| > 3 rad/s, |a| > 25).
  set_accel_bias_active(imu.gyro_rad_s.norm() < 3.0F && imu.accel_m_s2.norm() < 25.0F);

  // Output predictor at the current time, every tick, with the filter's biases and the attitude
  // correction.
  out_.gyro_bias_rad_s = x_.gyro_bias_rad_s;
  out_.accel_bias_m_s2 = x_.accel_bias_m_s2;
  ekf::propagate(out_, imu.gyro_rad_s, imu.accel_m_s2, imu.dt_s);
  out_.q_nb = (ekf::rotation(att_correction_rad_s_ * imu.dt_s) * out_.q_nb).normalized();

  // Down-sampling to the filter period (EKF2): delta angles composed to first order (the coning
  // term), delta velocities rotated into the body frame at the period's start.
  const Eigen::Vector3f dang = imu.gyro_rad_s * imu.dt_s;
  const Eigen::Vector3f dvel = imu.accel_m_s2 * imu.dt_s;
  delta_vel_ += dvel + delta_angle_.cross(dvel);
  delta_angle_ += dang + 0.5F * delta_angle_.cross(dang);
  delta_dt_s_ += imu.dt_s;
  if (delta_dt_s_ >= static_cast<float>(kFilterPeriodUs) * 1e-6F - 0.5F * imu.dt_s) {
    ImuSample period = imu;
    period.dt_s = delta_dt_s_;
    period.gyro_rad_s = delta_angle_ / delta_dt_s_;
    period.accel_m_s2 = delta_vel_ / delta_dt_s_;
    imu_buffer_.push(BufferedImu{period, out_.q_nb, out_.vel_ned - vel_correction_sum_,
                                 out_.pos_ned - pos_correction_sum_});
    delta_angle_.setZero();
    delta_vel_.setZero();
    delta_dt_s_ = 0.0F;
  }

  // The filter steps through every buffered period older than the horizon (one every other tick
  // once the buffer holds the horizon); a tick without a step fuses one group instead, so no
  // tick carries both.
  bool stepped = false;
  while (!imu_buffer_.empty() &&
         (imu_buffer_.oldest().imu.time_us + horizon_us_ <= imu.time_us || imu_buffer_.full())) {
    BufferedImu delayed = imu_buffer_.oldest();
    imu_buffer_.pop();
    delayed.vel_ned += vel_correction_sum_;
    delayed.pos_ned += pos_correction_sum_;
    predict(delayed.imu);
    stepped = true;
    if (!healthy()) {
      reset_from_sensors();
      break;
    }
    correct_output(delayed);
  }
  if (!stepped) {
    fuse_due();
    if (!healthy()) reset_from_sensors();
  }
  publish_output(imu);
}

void Ekf::align(const ImuSample& imu) {
  // At rest: |f| near g and little rotation; motion restarts the average.
  const bool at_rest =
      std::fabs(imu.accel_m_s2.norm() - kGravity) < 1.0F && imu.gyro_rad_s.norm() < 0.2F;
  if (!at_rest || align_imu_count_ == 0) {
    align_start_us_ = imu.time_us;
    align_accel_sum_.setZero();
    align_gyro_sum_.setZero();
    align_imu_count_ = 0;
  }
  if (at_rest) {
    align_accel_sum_ += imu.accel_m_s2;
    align_gyro_sum_ += imu.gyro_rad_s;
    ++align_imu_count_;
  }
  // The sensors' queues are not needed before the filter starts: keep only the newest samples.
  gps_queue_.clear();
  baro_queue_.clear();
  mag_queue_.clear();
  airspeed_queue_.clear();
  if (align_imu_count_ < 2 || imu.time_us < align_start_us_ + cfg_.align_time_us || !have_mag_ ||
      !have_baro_)
    return;
  time_us_ = imu.time_us;
  initialise(align_accel_sum_ / static_cast<float>(align_imu_count_), last_mag_, last_baro_alt_m_,
             false);
  // On the ground the gyro's average is its bias: the filter starts from it with a small sigma
  // instead of EKF2's 0.1 rad/s, which the launch's GPS and magnetometer corrections would
  // otherwise push about (a 0.025 rad/s yaw-rate bias, 5 deg in the climb-out, on some seeds).
  x_.gyro_bias_rad_s = align_gyro_sum_ / static_cast<float>(align_imu_count_);
  for (int k = 0; k < 3; ++k)
    P_(kGyroBias + k, kGyroBias + k) = sq(cfg_.align_gyro_bias_sigma_rad_s);
  x_.pos_ned.setZero();  // the origin is where the filter aligned
  x_.vel_ned.setZero();
  baro_offset_m_ = last_baro_alt_m_;
  out_ = x_;
  publish_output(imu);
}

void Ekf::initialise(const Eigen::Vector3f& accel, const Eigen::Vector3f& mag, float baro_alt_m,
                     bool keep_attitude) {
  if (!keep_attitude || !x_.q_nb.coeffs().allFinite()) {
    x_.q_nb = attitude_from(accel, mag, cfg_.mag_declination_rad);
  }
  x_.gyro_bias_rad_s.setZero();
  x_.accel_bias_m_s2.setZero();
  x_.mag_earth_gauss = x_.q_nb * mag;
  x_.mag_body_gauss.setZero();
  x_.wind_ne_m_s.setZero();
  if (!x_.vel_ned.allFinite()) x_.vel_ned.setZero();
  if (!x_.pos_ned.allFinite()) x_.pos_ned.setZero();
  x_.pos_ned.z() = -(baro_alt_m - baro_offset_m_);

  P_.setZero();
  covariance_finite_ = true;
  const float tilt_var = sq(cfg_.angle_error_init_rad);
  P_(kTheta, kTheta) = tilt_var;
  P_(kTheta + 1, kTheta + 1) = tilt_var;
  P_(kTheta + 2, kTheta + 2) = sq(cfg_.heading_noise_rad);
  for (int k = 0; k < 3; ++k) {
    P_(kVel + k, kVel + k) = sq(cfg_.gps_vel_noise_m_s);
    P_(kGyroBias + k, kGyroBias + k) = sq(cfg_.gyro_bias_init_rad_s);
    P_(kAccelBias + k, kAccelBias + k) = sq(cfg_.accel_bias_init_m_s2);
    P_(kMagEarth + k, kMagEarth + k) = sq(cfg_.mag_noise_gauss);
    P_(kMagBody + k, kMagBody + k) = sq(cfg_.mag_noise_gauss);
  }
  P_(kPos, kPos) = P_(kPos + 1, kPos + 1) = sq(cfg_.gps_pos_noise_m);
  P_(kPos + 2, kPos + 2) = sq(cfg_.baro_noise_m);
  // The earth field is the measured one rotated by the initial attitude, so it carries the
  // attitude's error: m_true = exp(dtheta) m_est, i.e. dm = -[m]x dtheta. Its covariance and
  // cross-covariance say so (EKF2 gives the field only the magnetometer's noise, uncorrelated:
  // with a noise matched to a good magnetometer the filter then takes the alignment's tilt error
  // as known and keeps it for a minute; shared/estimation/README.md, consistency).
  Eigen::Matrix3f m_cross;
  const Eigen::Vector3f& m = x_.mag_earth_gauss;
  m_cross << 0.0F, m.z(), -m.y(), -m.z(), 0.0F, m.x(), m.y(), -m.x(), 0.0F;  // -[m]x
  const Eigen::Matrix3f j_p = m_cross * P_.block<3, 3>(kTheta, kTheta);
  P_.block<3, 3>(kMagEarth, kMagEarth) += j_p * m_cross.transpose();
  P_.block<3, 3>(kMagEarth, kTheta) = j_p;
  P_.block<3, 3>(kTheta, kMagEarth) = j_p.transpose();
  accel_bias_var_saved_ = P_.diagonal().segment<3>(kAccelBias);
  active_ = ekf::ActiveStates{};
  decl_fused_ = false;

  status_.tilt_align = true;
  status_.yaw_align = true;
  status_.gps = false;  // the next GPS sample starts aiding with a velocity/position reset
  status_.wind = false;
  status_.mag_3d = true;
  status_.mag_dec = true;
  status_.baro_hgt = true;
  status_.gps_hgt = false;
  status_.fuse_aspd = false;
  last_gps_fused_us_ = last_gps_pos_fused_us_ = last_gps_sample_us_ = time_us_;
  last_hgt_fused_us_ = last_airspeed_fused_us_ = last_beta_fused_us_ = time_us_;
  last_good_vert_accel_us_ = time_us_;
  bad_vert_accel_seen_ = false;
  status_.fuse_beta = false;
  aligned_ = true;
}

void Ekf::reset_from_sensors() {
  // Attitude: kept in the air when still finite (the specific force is not gravity while
  // manoeuvring); otherwise tilt from the filtered accelerometer and heading from the field.
  const bool in_air = last_tas_m_s_ > cfg_.airspeed_threshold_m_s;
  ++status_.filter_reset_count;
  status_.reset_from_sensors = true;
  status_.filter_fault_flags |= static_cast<std::uint16_t>(FilterFault::Covariance);
  if (!x_.all_finite()) {
    const Eigen::Quaternionf q = x_.q_nb;
    x_ = ekf::State{};
    if (q.coeffs().allFinite()) x_.q_nb = q;
  }
  if (have_gps_) {
    x_.pos_ned = last_gps_.pos_ned_m;
    x_.vel_ned = last_gps_.vel_ned_m_s;
  }
  initialise(accel_filtered_, last_mag_, last_baro_alt_m_, in_air);
  out_ = x_;
  att_correction_rad_s_.setZero();
  // Buffered outputs restart from the reset state.
  vel_correction_sum_.setZero();
  pos_correction_sum_.setZero();
  for (std::size_t k = 0; k < imu_buffer_.size(); ++k) {
    imu_buffer_.at(k).q_nb = x_.q_nb;
    imu_buffer_.at(k).vel_ned = x_.vel_ned;
    imu_buffer_.at(k).pos_ned = x_.pos_ned;
  }
}

void Ekf::set_accel_bias_active(bool active) {
  if (active == active_.accel_bias) return;
  if (!active) {
    // Frozen: the variances are kept aside and the rows and columns zeroed, so no fusion moves
    // the biases (EKF2's inhibition during high rates or accelerations).
    accel_bias_var_saved_ = P_.diagonal().segment<3>(kAccelBias);
    P_.middleRows<3>(kAccelBias).setZero();
    P_.middleCols<3>(kAccelBias).setZero();
  } else {
    for (int k = 0; k < 3; ++k) P_(kAccelBias + k, kAccelBias + k) = accel_bias_var_saved_(k);
  }
  active_.accel_bias = active;
}

bool Ekf::reset_imu_bias() {
  constexpr std::uint64_t kMinIntervalUs = 10'000'000;  // ECL's 10 s between bias resets
  if (time_us_ - last_imu_bias_reset_us_ < kMinIntervalUs) return false;
  x_.gyro_bias_rad_s.setZero();
  x_.accel_bias_m_s2.setZero();
  P_.middleRows<6>(kGyroBias).setZero();
  P_.middleCols<6>(kGyroBias).setZero();
  static_assert(kAccelBias == kGyroBias + 3, "the bias states are adjacent");
  const Eigen::Vector3f accel_var = Eigen::Vector3f::Constant(sq(cfg_.accel_bias_init_m_s2));
  for (int k = 0; k < 3; ++k) {
    P_(kGyroBias + k, kGyroBias + k) = sq(cfg_.gyro_bias_init_rad_s);
    // A frozen accelerometer bias (set_accel_bias_active) takes the variance when it resumes.
    if (active_.accel_bias) P_(kAccelBias + k, kAccelBias + k) = accel_var(k);
  }
  accel_bias_var_saved_ = accel_var;
  last_imu_bias_reset_us_ = time_us_;
  return true;
}

void Ekf::predict(const ImuSample& imu) {
  ekf::predict_covariance(P_, x_, imu.accel_m_s2, imu.dt_s, cfg_, active_);
  // The prediction rewrites the attitude, velocity and position rows (and their mirrored
  // columns); the rest only gains its finite process noise.
  covariance_finite_ = std::isfinite(P_.topRows<9>().sum());
  ekf::propagate(x_, imu.gyro_rad_s, imu.accel_m_s2, imu.dt_s);
  time_us_ = imu.time_us;
}

void Ekf::fuse_due() {
  // One fusion group per fusion tick (GPS velocity, GPS position, magnetometer x and y,
  // magnetometer z and declination, air data): GPS when due, else the one whose oldest due
  // sample has waited longest (ties in that order), one sample of it; the others stay queued. The
  // sensors' rates (5 + 5 + 20 + 20 + 50 Hz of groups) use 100 of the 125 fusion ticks a second, so
  // a deferred sample waits a fusion tick or two.
  const auto due = [this](const auto& q) { return !q.empty() && q.oldest().time_us <= time_us_; };
  const bool gps_pos_due = have_gps_pos_pending_;
  const bool gps_vel_due = !gps_pos_due && due(gps_queue_);
  const bool mag_z_due = have_mag_pending_;
  const bool mag_due = !mag_z_due && due(mag_queue_);
  const bool baro_due = due(baro_queue_);
  const bool air_due = due(airspeed_queue_);
  FusionGroup group = FusionGroup::None;
  std::uint64_t oldest = time_us_ + 1;
  const auto consider = [&](bool is_due, std::uint64_t t, FusionGroup g) {
    if (is_due && t < oldest) {
      oldest = t;
      group = g;
    }
  };
  // GPS first (10 of the 125 fusion ticks a second): its position is the measurement that a
  // wait costs most (speed x wait), the others then wait at most a tick more.
  consider(gps_vel_due, 0, FusionGroup::GpsVel);
  consider(gps_pos_due, 0, FusionGroup::GpsPos);
  consider(mag_due, mag_due ? mag_queue_.oldest().time_us : 0, FusionGroup::Mag);
  consider(mag_z_due, mag_pending_.time_us, FusionGroup::MagZ);
  consider(baro_due, baro_due ? baro_queue_.oldest().time_us : 0, FusionGroup::AirData);
  consider(air_due, air_due ? airspeed_queue_.oldest().time_us : 0, FusionGroup::AirData);
  const auto groups_due = static_cast<std::uint32_t>(gps_vel_due || gps_pos_due) +
                          static_cast<std::uint32_t>(mag_due || mag_z_due) +
                          static_cast<std::uint32_t>(baro_due || air_due);
  if (groups_due > 1) status_.fusion_deferred += groups_due - 1;
  switch (group) {
    case FusionGroup::GpsVel: {
      const GpsSample g = gps_queue_.oldest();
      gps_queue_.pop();
      fuse_gps_vel(g);
      break;
    }
    case FusionGroup::GpsPos:
      have_gps_pos_pending_ = false;
      fuse_gps_pos(gps_pos_pending_);
      break;
    case FusionGroup::Mag: {
      const MagSample m = mag_queue_.oldest();
      mag_queue_.pop();
      fuse_mag(m);
      break;
    }
    case FusionGroup::MagZ:
      have_mag_pending_ = false;
      fuse_mag_z_declination(mag_pending_);
      break;
    case FusionGroup::AirData: {
      if (baro_due) {
        const BaroSample b = baro_queue_.oldest();
        baro_queue_.pop();
        fuse_baro(b);
      }
      if (air_due) {
        const AirspeedSample a = airspeed_queue_.oldest();
        airspeed_queue_.pop();
        fuse_airspeed(a);
        // Sideslip rides with airspeed: in the air (airspeed fused in the last second), every
        // 150 ms.
        if (cfg_.fuse_beta && active_.wind && time_us_ < last_airspeed_fused_us_ + 1'000'000 &&
            time_us_ >= last_beta_fused_us_ + kBetaIntervalUs) {
          fuse_sideslip();
        }
      }
      break;
    }
    case FusionGroup::None:
      break;
  }
  end_fusion();
  control_height_timeouts();
  status_.last_tick_fusion = group;
  status_.fuse_aspd = time_us_ < last_airspeed_fused_us_ + 1'000'000;
  // No GPS for 10 s ends GPS aiding (EKF2); its return restarts it with a reset to GPS.
  if (status_.gps && time_us_ > last_gps_sample_us_ + kGpsLostUs) status_.gps = false;
}

float Ekf::since_valid_s(std::uint64_t valid_us) const {
  return time_us_ > valid_us ? static_cast<float>(time_us_ - valid_us) * 1e-6F : 0.0F;
}

float Ekf::test_ratio(const ekf::Observation& o, float measured, float var, float gate) const {
  // H P H^T over the upper triangle (within a fusion group only it is current): the Jacobian rows
  // list their indices in ascending order, so each pair j < k is P(index_j, index_k), counted
  // twice.
  float s = var;
  for (int j = 0; j < o.h.n; ++j) {
    const int a = o.h.index[static_cast<std::size_t>(j)];
    const float hj = o.h.value[static_cast<std::size_t>(j)];
    float row = 0.5F * hj * P_(a, a);
    for (int k = j + 1; k < o.h.n; ++k)
      row += o.h.value[static_cast<std::size_t>(k)] * P_(a, o.h.index[static_cast<std::size_t>(k)]);
    s += 2.0F * hj * row;
  }
  float innov = measured - o.predicted;
  for (int j = 0; j < o.h.n; ++j)
    innov -= o.h.value[static_cast<std::size_t>(j)] * dx_(o.h.index[static_cast<std::size_t>(j)]);
  return innov * innov / (gate * gate * s);
}

Ekf::Fusion Ekf::fuse_scalar(const ekf::Observation& o, float measured, float var, bool wind_only) {
  // P H^T from the few non-zero columns of H, read from the upper triangle (column above the
  // diagonal, row beyond it).
  ekf::ErrorVector pht = ekf::ErrorVector::Zero();
  for (int j = 0; j < o.h.n; ++j) {
    const int c = o.h.index[static_cast<std::size_t>(j)];
    const float h = o.h.value[static_cast<std::size_t>(j)];
    for (int i = 0; i <= c; ++i) pht(i) += P_(i, c) * h;
    for (int i = c + 1; i < kNumStates; ++i) pht(i) += P_(c, i) * h;
  }
  float s = var;
  float innov = measured - o.predicted;
  for (int j = 0; j < o.h.n; ++j) {
    const int c = o.h.index[static_cast<std::size_t>(j)];
    s += o.h.value[static_cast<std::size_t>(j)] * pht(c);
    innov -= o.h.value[static_cast<std::size_t>(j)] * dx_(c);  // the group's earlier corrections
  }
  if (!finite_positive(s) || !std::isfinite(innov)) return Fusion::Numerical;
  ekf::ErrorVector k = pht / s;
  // Joseph form expanded, valid for a gain with zeroed rows too:
  // (I - K H) P (I - K H)^T + K R K^T = P - K (PH^T)^T - (PH^T) K^T + S K K^T,
  // over the upper triangle. Unmasked (K = PH^T / S) it reduces to P - (PH^T) K^T, one product
  // per element. Masked to the wind (K zero above kWind) only the wind columns change.
  if (!wind_only) {
    for (int j = 0; j < kNumStates; ++j) {
      const float kj = k(j);
      float* col = &P_(0, j);
      for (int i = 0; i <= j; ++i) col[i] -= pht(i) * kj;
    }
    fusion_first_col_ = 0;
  } else {
    k.head<kWind>().setZero();
    for (int j = kWind; j < kNumStates; ++j) {
      const float kj = k(j), pj = pht(j), skj = s * kj;
      float* col = &P_(0, j);
      for (int i = 0; i <= j; ++i) col[i] -= k(i) * pj + pht(i) * kj - k(i) * skj;
    }
    fusion_first_col_ = std::min(fusion_first_col_, static_cast<int>(kWind));
  }
  dx_ += k * innov;
  return Fusion::Fused;
}

void Ekf::end_fusion() {
  if (fusion_first_col_ >= kNumStates) return;
  // The columns the group changed are mirrored and summed: a NaN or an infinity in them (or an
  // overflow, itself a divergence) makes the sum non-finite.
  float sum = 0.0F;
  for (int j = fusion_first_col_; j < kNumStates; ++j) {
    for (int i = 0; i < j; ++i) {
      const float v = P_(i, j);
      P_(j, i) = v;
      sum += v;
    }
    sum += P_(j, j);
  }
  covariance_finite_ = std::isfinite(sum);
  fusion_first_col_ = kNumStates;
  ekf::inject(x_, dx_);
  dx_.setZero();
}

void Ekf::reset_velocity_position(const GpsSample& g) {
  x_.vel_ned = g.vel_ned_m_s;
  x_.pos_ned.head<2>() = g.pos_ned_m.head<2>();
  P_.middleRows<3>(kVel).setZero();
  P_.middleCols<3>(kVel).setZero();
  P_.middleRows<2>(kPos).setZero();
  P_.middleCols<2>(kPos).setZero();
  for (int k = 0; k < 3; ++k) P_(kVel + k, kVel + k) = sq(cfg_.gps_vel_noise_m_s);
  for (int k = 0; k < 2; ++k) P_(kPos + k, kPos + k) = sq(cfg_.gps_pos_noise_m);
  last_gps_fused_us_ = last_gps_pos_fused_us_ = time_us_;
}

namespace {

/// A state element observed directly, predicted at its current value.
ekf::Observation state_observation(int index, float value) {
  ekf::Observation o = ekf::observe_state(index);
  o.predicted = value;
  return o;
}

void set_check(EkfStatus& status, InnovationCheck bit, bool failed) {
  const auto b = static_cast<std::uint16_t>(bit);
  status.innovation_check_flags = static_cast<std::uint16_t>(
      failed ? (status.innovation_check_flags | b) : (status.innovation_check_flags & ~b));
}

}  // namespace

void Ekf::fuse_gps_vel(const GpsSample& g) {
  last_gps_sample_us_ = time_us_;
  gps_delayed_ = g;
  have_gps_delayed_ = true;
  if (!status_.gps) {
    // Aiding starts with velocity and position reset to GPS (as EKF2 does).
    end_fusion();
    reset_velocity_position(g);
    status_.gps = true;
    return;
  }
  // The velocity axes pass or fail together.
  const float var_v = sq(cfg_.gps_vel_noise_m_s);
  float ratio_v = 0.0F;
  for (int k = 0; k < 3; ++k) {
    ratio_v = std::max(ratio_v, test_ratio(state_observation(kVel + k, x_.vel_ned(k)),
                                           g.vel_ned_m_s(k), var_v, cfg_.gps_vel_gate));
  }
  status_.vel_test_ratio = std::sqrt(ratio_v);
  // The IMU blame check's vertical velocity innovation (no correction is pending yet).
  gps_vel_d_innov_m_s_ = x_.vel_ned.z() - g.vel_ned_m_s.z();
  gps_vel_d_innov_var_ = P_(kVel + 2, kVel + 2) + var_v;
  set_check(status_, InnovationCheck::Vel, ratio_v > 1.0F);
  // The position of the same sample is the next group.
  gps_pos_pending_ = g;
  have_gps_pos_pending_ = true;
  if (ratio_v > 1.0F) {
    ++status_.gps_vel.rejected;
    return;
  }
  for (int k = 0; k < 3; ++k) {
    if (fuse_scalar(state_observation(kVel + k, x_.vel_ned(k)), g.vel_ned_m_s(k), var_v, false) ==
        Fusion::Numerical) {
      status_.filter_fault_flags |= static_cast<std::uint16_t>(
          static_cast<unsigned>(FilterFault::VelN) << static_cast<unsigned>(k));
    }
  }
  ++status_.gps_vel.fused;
  last_gps_fused_us_ = time_us_;
}

void Ekf::fuse_gps_pos(const GpsSample& g) {
  if (!status_.gps) return;  // aiding ended (or restarted) since the velocity half
  // The position is valid at g.time_us, but the velocity half took the fusion tick of that
  // time, so the filter has stepped on since: the sample is carried to the state's time on the
  // filter's velocity (README.md, "Measurements carried to the state's time").
  const Eigen::Vector3f pos = g.pos_ned_m + x_.vel_ned * since_valid_s(g.time_us);
  // North and east pass or fail together.
  const float var_p = sq(cfg_.gps_pos_noise_m);
  float ratio_p = 0.0F;
  for (int k = 0; k < 2; ++k) {
    ratio_p = std::max(ratio_p, test_ratio(state_observation(kPos + k, x_.pos_ned(k)), pos(k),
                                           var_p, cfg_.gps_pos_gate));
  }
  status_.pos_test_ratio = std::sqrt(ratio_p);
  set_check(status_, InnovationCheck::PosNe, ratio_p > 1.0F);
  if (ratio_p <= 1.0F) {
    for (int k = 0; k < 2; ++k) {
      if (fuse_scalar(state_observation(kPos + k, x_.pos_ned(k)), pos(k), var_p, false) ==
          Fusion::Numerical) {
        status_.filter_fault_flags |= static_cast<std::uint16_t>(
            static_cast<unsigned>(FilterFault::PosN) << static_cast<unsigned>(k));
      }
    }
    ++status_.gps_pos.fused;
    last_gps_pos_fused_us_ = last_gps_fused_us_ = time_us_;
  } else {
    ++status_.gps_pos.rejected;
  }
  if (status_.gps_hgt) fuse_gps_height(pos.z());
  // Persistently refused, the filter has drifted from GPS, which wins (EKF2: no velocity or
  // position fusion for the timeout, or no position fusion for twice that).
  if (time_us_ > last_gps_fused_us_ + cfg_.gps_reset_timeout_us ||
      time_us_ > last_gps_pos_fused_us_ + 2ULL * cfg_.gps_reset_timeout_us) {
    end_fusion();
    reset_velocity_position(g);
    ++status_.vel_reset_count;
    ++status_.pos_reset_count;
  }
}

void Ekf::fuse_baro(const BaroSample& b) {
  baro_delayed_ = b;
  have_baro_delayed_ = true;
  // Valid at b.time_us, fused at the state's time (the first filter step at or after it, or a
  // step or two later when another group took the fusion tick): carried on the filter's vertical
  // velocity (README.md, "Measurements carried to the state's time").
  const float height = b.alt_m - baro_offset_m_ - x_.vel_ned.z() * since_valid_s(b.time_us);
  if (!status_.baro_hgt) {
    // Not the height source: its offset follows the estimate (EKF2: a 10 s low-pass, its rate
    // limited to 0.1 m/s), so a switch back starts near the current height.
    const float dt_s =
        std::clamp(static_cast<float>(b.time_us - last_baro_offset_us_) * 1e-6F, 0.0F, 1.0F);
    last_baro_offset_us_ = b.time_us;
    baro_offset_m_ +=
        dt_s * std::clamp(0.1F * (b.alt_m + x_.pos_ned.z() - baro_offset_m_), -0.1F, 0.1F);
    return;
  }
  ekf::Observation o = ekf::observe_state(kPos + 2, -1.0F);
  o.predicted = -x_.pos_ned.z();
  const float var = sq(cfg_.baro_noise_m);
  // The IMU blame check's height innovation (the group's first fusion: nothing pending).
  baro_innov_m_ = x_.pos_ned.z() + height;
  baro_innov_var_m2_ = P_(kPos + 2, kPos + 2) + var;
  const float ratio = test_ratio(o, height, var, cfg_.baro_gate);
  status_.hgt_test_ratio = std::sqrt(ratio);
  const auto bit = static_cast<std::uint16_t>(InnovationCheck::PosD);
  if (ratio <= 1.0F) {
    status_.innovation_check_flags =
        static_cast<std::uint16_t>(status_.innovation_check_flags & ~bit);
    if (fuse_scalar(o, height, var, false) == Fusion::Numerical) {
      status_.filter_fault_flags |= static_cast<std::uint16_t>(FilterFault::PosD);
    }
    ++status_.baro.fused;
    last_hgt_fused_us_ = time_us_;
    return;
  }
  status_.innovation_check_flags = static_cast<std::uint16_t>(status_.innovation_check_flags | bit);
  ++status_.baro.rejected;
}

void Ekf::fuse_gps_height(float pos_d_m) {
  ekf::Observation o = ekf::observe_state(kPos + 2, -1.0F);
  o.predicted = -x_.pos_ned.z();
  const float var = sq(kGpsHgtNoiseScale * cfg_.gps_pos_noise_m);
  const float height = -pos_d_m;
  // EKF2 gates GPS height with EKF2_BARO_GATE.
  const float ratio = test_ratio(o, height, var, cfg_.baro_gate);
  status_.hgt_test_ratio = std::sqrt(ratio);
  set_check(status_, InnovationCheck::PosD, ratio > 1.0F);
  if (ratio > 1.0F) {
    ++status_.gps_height.rejected;
    return;
  }
  if (fuse_scalar(o, height, var, false) == Fusion::Numerical) {
    status_.filter_fault_flags |= static_cast<std::uint16_t>(FilterFault::PosD);
  }
  ++status_.gps_height.fused;
  last_hgt_fused_us_ = time_us_;
}

void Ekf::control_height_timeouts() {
  const bool baro_fresh = have_baro_delayed_ && time_us_ < baro_delayed_.time_us + kBaroFreshUs;
  const bool gps_fresh = have_gps_delayed_ && time_us_ < gps_delayed_.time_us + kGpsFreshUs;
  // Accelerometer clipping shows as a height and a vertical velocity error that agree, the
  // inertial solution falling (EKF2; only while baro height and GPS velocity are independent).
  const float lim2 = sq(kVertInnovTestLim);
  const bool bad_vert_accel = status_.baro_hgt && baro_fresh && gps_fresh &&
                              gps_vel_d_innov_m_s_ > 0.0F &&
                              sq(baro_innov_m_ * gps_vel_d_innov_m_s_) >
                                  sq(lim2) * (baro_innov_var_m2_ * gps_vel_d_innov_var_);
  if (bad_vert_accel) {
    last_bad_vert_accel_us_ = time_us_;
    bad_vert_accel_seen_ = true;
  } else {
    last_good_vert_accel_us_ = time_us_;
  }
  const bool hgt_timeout = time_us_ > last_hgt_fused_us_ + cfg_.hgt_reset_timeout_us;
  const bool bad_accel_timeout = time_us_ > last_good_vert_accel_us_ + kBadAccelResetUs;
  if (!hgt_timeout && !bad_accel_timeout) return;
  if (status_.baro_hgt) {
    // GPS height is accurate for every sample the estimator is given (the integrator passes only
    // fixes within EKF2_REQ_EPV; README.md): GPS wins unless the IMU is to blame.
    const bool imu_blamed =
        bad_vert_accel_seen_ && time_us_ < last_bad_vert_accel_us_ + kBadAccelProbationUs;
    if (gps_fresh && (!imu_blamed || !baro_fresh)) {
      set_height_source(true);
      reset_height_to_gps();
    } else if (baro_fresh) {
      reset_height_to_baro();
    }
  } else if (status_.gps_hgt) {
    // Back to the barometer only when GPS has stopped (EKF2's other reason, an inaccurate GPS,
    // cannot happen here).
    if (baro_fresh && !gps_fresh) {
      set_height_source(false);
      reset_height_to_baro();
    } else if (gps_fresh) {
      reset_height_to_gps();
    }
  }
}

void Ekf::set_height_source(bool gps) {
  if (status_.gps_hgt == gps) return;
  status_.gps_hgt = gps;
  status_.baro_hgt = !gps;
  ++status_.hgt_source_switch_count;
  status_.hgt_source_switch_us = time_us_;
  last_baro_offset_us_ = baro_delayed_.time_us;
}

void Ekf::reset_height_to_baro() {
  x_.pos_ned.z() = -(baro_delayed_.alt_m - baro_offset_m_);
  P_.middleRows<1>(kPos + 2).setZero();
  P_.middleCols<1>(kPos + 2).setZero();
  P_(kPos + 2, kPos + 2) = sq(cfg_.baro_noise_m);
  last_hgt_fused_us_ = time_us_;
  last_good_vert_accel_us_ = time_us_;
  ++status_.hgt_reset_count;
}

void Ekf::reset_height_to_gps() {
  // Height and vertical velocity from the sample (EKF2's resetHeight with GPS height), their
  // correlations cleared.
  x_.pos_ned.z() = gps_delayed_.pos_ned_m.z();
  x_.vel_ned.z() = gps_delayed_.vel_ned_m_s.z();
  for (int i : {kVel + 2, kPos + 2}) {
    P_.middleRows<1>(i).setZero();
    P_.middleCols<1>(i).setZero();
  }
  P_(kVel + 2, kVel + 2) = sq(cfg_.gps_vel_noise_m_s);
  P_(kPos + 2, kPos + 2) = sq(kGpsHgtNoiseScale * cfg_.gps_pos_noise_m);
  last_hgt_fused_us_ = time_us_;
  last_good_vert_accel_us_ = time_us_;
  ++status_.hgt_reset_count;
}

void Ekf::fuse_mag(const MagSample& m) {
  const float var = sq(cfg_.mag_noise_gauss);
  float ratio = 0.0F;
  std::uint16_t failed = 0;
  // The three axes' observations at the group's state: gated here, x and y fused from them.
  std::array<ekf::Observation, 3> obs;
  for (int k = 0; k < 3; ++k) {
    obs[static_cast<std::size_t>(k)] = ekf::observe_mag(x_, k);
    const float r =
        test_ratio(obs[static_cast<std::size_t>(k)], m.field_gauss(k), var, cfg_.mag_gate);
    if (r > 1.0F) failed = static_cast<std::uint16_t>(failed | (8U << static_cast<unsigned>(k)));
    ratio = std::max(ratio, r);
  }
  status_.mag_test_ratio = std::sqrt(ratio);
  constexpr std::uint16_t kMagBits = 8U | 16U | 32U;
  status_.innovation_check_flags =
      static_cast<std::uint16_t>((status_.innovation_check_flags & ~kMagBits) | failed);
  if (failed != 0) {
    // Any axis over the gate refuses all three (EKF2).
    ++status_.mag.rejected;
    return;
  }
  for (int k = 0; k < 2; ++k) fuse_mag_axis(obs[static_cast<std::size_t>(k)], m, k);
  // The z axis and the declination are the next group (a tick's budget holds two of these
  // scalar fusions beside the output predictor).
  mag_pending_ = m;
  have_mag_pending_ = true;
}

void Ekf::fuse_mag_axis(const ekf::Observation& o, const MagSample& m, int axis) {
  if (fuse_scalar(o, m.field_gauss(axis), sq(cfg_.mag_noise_gauss), false) == Fusion::Numerical) {
    status_.filter_fault_flags |= static_cast<std::uint16_t>(
        static_cast<unsigned>(FilterFault::MagX) << static_cast<unsigned>(axis));
  }
}

void Ekf::fuse_mag_z_declination(const MagSample& m) {
  fuse_mag_axis(ekf::observe_mag(x_, 2), m, 2);
  // The declination pseudo-measurement keeps the earth field pointing where the world magnetic
  // model says (EKF2 fuses it with 3-axis fusion, EKF2_DECL_TYPE bit 2).
  // The first one after the field's covariance was (re)initialised is tight (EKF2: 0.02 rad), so
  // the learnt field starts pointing the model's way; later ones are loose (EKF2_MAG_DECL noise).
  const float decl_sigma = decl_fused_ ? cfg_.mag_declination_noise_rad : kDeclinationInitSigmaRad;
  decl_fused_ = true;
  if (fuse_scalar(ekf::observe_declination(x_), cfg_.mag_declination_rad, sq(decl_sigma), false) ==
      Fusion::Numerical) {
    status_.filter_fault_flags |= static_cast<std::uint16_t>(FilterFault::Declination);
  }
  ++status_.mag.fused;
}

void Ekf::fuse_airspeed(const AirspeedSample& a) {
  if (a.tas_m_s < cfg_.airspeed_threshold_m_s) return;  // EKF2_ARSP_THR: not flying yet
  const float var = sq(cfg_.eas_noise_m_s);
  if (!active_.wind) {
    // Wind starts as the difference of ground velocity and airspeed along the heading.
    const Eigen::Vector3f x_b = x_.q_nb * Eigen::Vector3f::UnitX();
    const float yaw = std::atan2(x_b.y(), x_b.x());
    x_.wind_ne_m_s =
        x_.vel_ned.head<2>() - a.tas_m_s * Eigen::Vector2f(std::cos(yaw), std::sin(yaw));
    const float wind_var = var + std::max(P_(kVel, kVel), P_(kVel + 1, kVel + 1));
    P_(kWind, kWind) = P_(kWind + 1, kWind + 1) = wind_var;
    active_.wind = true;
    status_.wind = true;
  }
  const ekf::Observation o = ekf::observe_airspeed(x_);
  if (o.predicted < 1.0F) return;
  const float ratio = test_ratio(o, a.tas_m_s, var, cfg_.tas_gate);
  status_.tas_test_ratio = std::sqrt(ratio);
  const auto bit = static_cast<std::uint16_t>(InnovationCheck::Airspeed);
  if (ratio > 1.0F) {
    status_.innovation_check_flags =
        static_cast<std::uint16_t>(status_.innovation_check_flags | bit);
    ++status_.airspeed.rejected;
    return;
  }
  status_.innovation_check_flags =
      static_cast<std::uint16_t>(status_.innovation_check_flags & ~bit);
  // With GPS fused in the last second only the wind learns from airspeed (EKF2), so a pitot
  // error cannot pull the navigation states; without it airspeed carries velocity (dead
  // reckoning on air data and the wind).
  const bool gps_aiding = status_.gps && time_us_ < last_gps_fused_us_ + 1'000'000;
  if (fuse_scalar(o, a.tas_m_s, var, gps_aiding) == Fusion::Numerical) {
    status_.filter_fault_flags |= static_cast<std::uint16_t>(FilterFault::Airspeed);
  }
  ++status_.airspeed.fused;
  last_airspeed_fused_us_ = time_us_;
}

void Ekf::fuse_sideslip() {
  last_beta_fused_us_ = time_us_;
  const ekf::Observation o = ekf::observe_sideslip(x_);
  if (o.h.n == 0) return;
  const Eigen::Vector3f rel(x_.vel_ned.x() - x_.wind_ne_m_s.x(),
                            x_.vel_ned.y() - x_.wind_ne_m_s.y(), x_.vel_ned.z());
  if (rel.norm() < kBetaMinAirspeedMs) return;
  const float var = sq(cfg_.beta_noise_rad);
  const float ratio = test_ratio(o, 0.0F, var, cfg_.beta_gate);
  status_.beta_test_ratio = std::sqrt(ratio);
  const auto bit = static_cast<std::uint16_t>(InnovationCheck::Sideslip);
  if (ratio > 1.0F) {
    status_.innovation_check_flags =
        static_cast<std::uint16_t>(status_.innovation_check_flags | bit);
    ++status_.sideslip.rejected;
    return;
  }
  status_.innovation_check_flags =
      static_cast<std::uint16_t>(status_.innovation_check_flags & ~bit);
  // The same rule as airspeed: with GPS aiding only the wind learns from it.
  const bool gps_aiding = status_.gps && time_us_ < last_gps_fused_us_ + 1'000'000;
  if (fuse_scalar(o, 0.0F, var, gps_aiding) == Fusion::Numerical) {
    status_.filter_fault_flags |= static_cast<std::uint16_t>(FilterFault::Sideslip);
  }
  ++status_.sideslip.fused;
  status_.fuse_beta = true;
}

bool Ekf::healthy() const {
  if (!x_.all_finite()) return false;
  if (!covariance_finite_) return false;
  for (int i = 0; i < kNumStates; ++i) {
    const bool inactive = (!active_.accel_bias && i >= kAccelBias && i < kAccelBias + 3) ||
                          (!active_.wind && i >= kWind);
    if (inactive) continue;
    if (!(P_(i, i) > 0.0F)) return false;
  }
  return true;
}

void Ekf::correct_output(const BufferedImu& delayed) {
  const float dt = delayed.imu.dt_s;
  // Attitude: a rate correction that removes half the error over the horizon (EKF2's gain
  // 0.5 dt / delay), applied to the coming output steps.
  const float delay_s = std::max(static_cast<float>(horizon_us_) * 1e-6F, dt);
  att_correction_rad_s_ = rotation_vector(x_.q_nb * delayed.q_nb.conjugate()) * (0.5F / delay_s);
  // Velocity and position: a share dt / tau of the error, added to every buffered output and the
  // current one (EKF2_TAU_VEL, EKF2_TAU_POS).
  const Eigen::Vector3f dv = (x_.vel_ned - delayed.vel_ned) * (dt / std::max(cfg_.tau_vel_s, dt));
  const Eigen::Vector3f dp = (x_.pos_ned - delayed.pos_ned) * (dt / std::max(cfg_.tau_pos_s, dt));
  vel_correction_sum_ += dv;
  pos_correction_sum_ += dp;
  out_.vel_ned += dv;
  out_.pos_ned += dp;
}

void Ekf::publish_output(const ImuSample& imu) {
  output_.time_us = imu.time_us;
  output_.q_nb = out_.q_nb;
  output_.vel_ned = out_.vel_ned;
  output_.pos_ned = out_.pos_ned;
  output_.rates_b = imu.gyro_rad_s - x_.gyro_bias_rad_s;
  output_.accel_b = imu.accel_m_s2 - x_.accel_bias_m_s2;
  output_.wind_ne_m_s = x_.wind_ne_m_s;
  output_.valid = aligned_ && out_.all_finite();
}

}  // namespace fc
