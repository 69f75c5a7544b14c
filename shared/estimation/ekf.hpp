// SPDX-License-Identifier: MIT
#pragma once
// The onboard estimator: an extended Kalman filter in the style of PX4 v1.10's EKF2 (see
// README.md for what is copied from it, what differs and why).
//
// Time: the filter runs on a delayed horizon (the longest configured sensor delay behind the
// newest IMU sample), so that every observation meets the state of its time of validity. A
// fixed-size ring buffer holds the IMU samples and the output predictor's states over the horizon;
// the output predictor integrates the newest IMU sample at the current time and is pulled towards
// the filter by EKF2's complementary corrections.
//
// Use: push_*() the sensor samples as they arrive (any order, at any rate), then update() with
// the IMU sample once per control tick. output() is what the controllers read.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "shared/estimation/ekf_config.hpp"
#include "shared/estimation/ekf_model.hpp"
#include "shared/estimation/ekf_samples.hpp"
#include "shared/estimation/ekf_status.hpp"
#include "shared/estimation/ring_buffer.hpp"

namespace fc {

/// The estimate at the current time (the newest IMU sample's).
struct EkfOutput {
  std::uint64_t time_us = 0;
  Eigen::Quaternionf q_nb = Eigen::Quaternionf::Identity();  ///< FRD body -> NED
  Eigen::Vector3f rates_b = Eigen::Vector3f::Zero();         ///< bias-corrected, rad/s, FRD
  Eigen::Vector3f accel_b = Eigen::Vector3f::Zero();         ///< bias-corrected, m/s^2, FRD
  Eigen::Vector3f vel_ned = Eigen::Vector3f::Zero();         ///< m/s
  Eigen::Vector3f pos_ned = Eigen::Vector3f::Zero();         ///< m from the origin
  Eigen::Vector2f wind_ne_m_s = Eigen::Vector2f::Zero();     ///< air velocity, m/s
  bool valid = false;  ///< aligned: attitude, velocity and position are usable
};

class Ekf {
 public:
  /// IMU/output samples over the horizon: kEkfMaxDelayUs at the filter period, and spare.
  static constexpr std::size_t kImuBufferLength = 32;
  /// The filter steps every 8 ms on IMU samples summed to that period (EKF2's
  /// FILTER_UPDATE_PERIOD_MS); at the 250 Hz control rate a prediction tick and a fusion tick
  /// alternate, while the output predictor runs every tick.
  static constexpr std::uint32_t kFilterPeriodUs = 8'000;

  /// The configuration must pass check(); a refused one leaves the filter unaligned for ever
  /// (config_error() says why).
  explicit Ekf(const EkfConfig& config = {});

  void push_gps(const GpsSample& s);
  void push_baro(const BaroSample& s);
  void push_mag(const MagSample& s);
  void push_airspeed(const AirspeedSample& s);
  /// One control tick: aligns on the ground first, then predicts, fuses what is due on the
  /// delayed horizon and runs the output predictor.
  void update(const ImuSample& imu);
  /// PX4 v1.10's Ekf::reset_imu_bias, which its ekf2 calls when sensor_selection's gyro or
  /// accelerometer device id changes (another chip's biases are not these): both bias states
  /// zeroed, their covariance rows and columns cleared and the variances set to the switch-on
  /// ones (gyro_bias_init_rad_s, accel_bias_init_m_s2). Refused (false) within 10 s of filter
  /// time of the last one, from the filter's start: ekf2 asks again every update until it passes.
  bool reset_imu_bias();

  const EkfOutput& output() const { return output_; }
  const EkfStatus& status() const { return status_; }
  EkfConfigError config_error() const { return config_error_; }
  /// The filter's state and covariance at the delayed horizon (time_delayed_us()).
  const ekf::State& state() const { return x_; }
  const ekf::Covariance& covariance() const { return P_; }
  std::uint64_t time_delayed_us() const { return time_us_; }
  std::uint32_t horizon_us() const { return horizon_us_; }

 private:
  struct BufferedImu {
    ImuSample imu;
    Eigen::Quaternionf q_nb = Eigen::Quaternionf::Identity();  ///< output state after `imu`
    Eigen::Vector3f vel_ned = Eigen::Vector3f::Zero();
    Eigen::Vector3f pos_ned = Eigen::Vector3f::Zero();
  };
  /// A scalar fusion's outcome.
  enum class Fusion : std::uint8_t { Fused, Numerical };

  void align(const ImuSample& imu);
  void initialise(const Eigen::Vector3f& accel, const Eigen::Vector3f& mag, float baro_alt_m,
                  bool keep_attitude);
  void reset_from_sensors();
  void set_accel_bias_active(bool active);
  void predict(const ImuSample& imu);
  void fuse_due();
  void fuse_gps_vel(const GpsSample& g);
  void fuse_gps_pos(const GpsSample& g);
  void fuse_baro(const BaroSample& b);
  /// GPS height (while it is the height source), a scalar of the GPS position group: the
  /// sample's down position carried to the state's time.
  void fuse_gps_height(float pos_d_m);
  /// The time from a sample's time of validity to the state's (0 if not later), s.
  float since_valid_s(std::uint64_t valid_us) const;
  /// EKF2's controlHeightSensorTimeouts(), once per fusion tick: the IMU blame check, and after
  /// the height timeout (or 0.5 s of bad vertical acceleration) a height reset to baro or GPS,
  /// switching the source (README.md, height source).
  void control_height_timeouts();
  void reset_height_to_baro();
  void reset_height_to_gps();
  void set_height_source(bool gps);
  /// The magnetometer's gate (all three axes) and its x and y axes; z and the declination follow
  /// as the next group.
  void fuse_mag(const MagSample& m);
  void fuse_mag_z_declination(const MagSample& m);
  void fuse_mag_axis(const ekf::Observation& o, const MagSample& m, int axis);
  void fuse_airspeed(const AirspeedSample& a);
  void fuse_sideslip();
  void reset_velocity_position(const GpsSample& g);
  /// innov^2 / (gate^2 S) of a measurement against the current covariance.
  float test_ratio(const ekf::Observation& o, float measured, float var, float gate) const;
  /// One scalar of a fusion group: the group is linearised at its first state (the correction
  /// accumulates in dx_ and the innovation accounts for it), the covariance is updated over its
  /// upper triangle; end_fusion() mirrors it and injects dx_ (a no-op when nothing is pending).
  Fusion fuse_scalar(const ekf::Observation& o, float measured, float var, bool wind_only);
  void end_fusion();
  bool healthy() const;
  void correct_output(const BufferedImu& delayed);
  void publish_output(const ImuSample& imu);

  EkfConfig cfg_;
  EkfConfigError config_error_ = EkfConfigError::None;
  std::uint32_t horizon_us_ = 0;
  ekf::State x_;
  ekf::Covariance P_ = ekf::Covariance::Zero();
  ekf::ActiveStates active_;
  Eigen::Vector3f accel_bias_var_saved_ = Eigen::Vector3f::Zero();
  std::uint64_t time_us_ = 0;  ///< the filter state's time (delayed horizon)
  bool aligned_ = false;
  float baro_offset_m_ = 0.0F;  ///< baro altitude at the origin's height
  /// The last barometer and GPS samples that reached the horizon (the height resets take them),
  /// and the innovations of the IMU blame check in EKF2's sign (state - measurement, down): the
  /// barometer's height and GPS's vertical velocity, with their variances.
  BaroSample baro_delayed_;
  GpsSample gps_delayed_;
  bool have_baro_delayed_ = false, have_gps_delayed_ = false;
  float baro_innov_m_ = 0.0F, baro_innov_var_m2_ = 0.0F;
  float gps_vel_d_innov_m_s_ = 0.0F, gps_vel_d_innov_var_ = 0.0F;
  std::uint64_t last_baro_offset_us_ = 0;  ///< the baro sample the offset last followed
  bool decl_fused_ = false;  ///< a declination fused since the field's covariance was reset

  // Sequential fusion within a group (fuse_scalar, end_fusion).
  ekf::ErrorVector dx_ = ekf::ErrorVector::Zero();
  int fusion_first_col_ =
      ekf::kNumStates;             ///< the first covariance column a pending fusion changed
  bool covariance_finite_ = true;  ///< the rows and columns the last step changed are all finite

  // IMU samples summed over the filter period: delta angle (rad) and delta velocity (m/s) in the
  // body frame at the period's start.
  Eigen::Vector3f delta_angle_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f delta_vel_ = Eigen::Vector3f::Zero();
  float delta_dt_s_ = 0.0F;
  // A GPS sample whose velocity is fused and whose position is next (the two are separate groups).
  GpsSample gps_pos_pending_;
  bool have_gps_pos_pending_ = false;
  // A magnetometer sample whose x and y axes are fused and whose z axis and declination are next.
  MagSample mag_pending_;
  bool have_mag_pending_ = false;

  RingBuffer<BufferedImu, kImuBufferLength> imu_buffer_;
  RingBuffer<GpsSample, 4> gps_queue_;
  RingBuffer<BaroSample, 16> baro_queue_;
  RingBuffer<MagSample, 16> mag_queue_;
  RingBuffer<AirspeedSample, 16> airspeed_queue_;

  // Output predictor.
  ekf::State out_;                                                  ///< q, v, p at the current time
  Eigen::Vector3f att_correction_rad_s_ = Eigen::Vector3f::Zero();  ///< NED
  // The velocity and position corrections summed since the buffer's entries were written: an
  // entry holds its output state less the sums at its push, so a correction of every buffered
  // output is one addition here (EKF2 adds it to each entry).
  Eigen::Vector3f vel_correction_sum_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f pos_correction_sum_ = Eigen::Vector3f::Zero();
  EkfOutput output_;

  // Alignment and the re-initialisation's sensor memory.
  ImuSample last_imu_;
  bool have_imu_ = false;
  std::uint64_t align_start_us_ = 0;
  Eigen::Vector3f align_accel_sum_ = Eigen::Vector3f::Zero();
  Eigen::Vector3f align_gyro_sum_ = Eigen::Vector3f::Zero();
  std::uint32_t align_imu_count_ = 0;
  Eigen::Vector3f accel_filtered_ = Eigen::Vector3f::Zero();  ///< low-passed specific force
  Eigen::Vector3f last_mag_ = Eigen::Vector3f::Zero();
  float last_baro_alt_m_ = 0.0F;
  bool have_mag_ = false, have_baro_ = false, have_gps_ = false;
  GpsSample last_gps_;
  float last_tas_m_s_ = 0.0F;

  // Persistent rejection and activity timers (delayed-horizon time, us).
  std::uint64_t last_gps_fused_us_ = 0;  ///< position or velocity
  std::uint64_t last_gps_pos_fused_us_ = 0;
  std::uint64_t last_gps_sample_us_ = 0;  ///< a sample reached the horizon (fused or not)
  std::uint64_t last_hgt_fused_us_ = 0;   ///< the height source's (baro or GPS)
  std::uint64_t last_bad_vert_accel_us_ = 0;
  std::uint64_t last_good_vert_accel_us_ = 0;
  bool bad_vert_accel_seen_ = false;  ///< last_bad_vert_accel_us_ is a real time
  std::uint64_t last_airspeed_fused_us_ = 0;
  std::uint64_t last_beta_fused_us_ = 0;      ///< last sideslip fusion attempt
  std::uint64_t last_imu_bias_reset_us_ = 0;  ///< reset_imu_bias()

  EkfStatus status_;
};

}  // namespace fc
