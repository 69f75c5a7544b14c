// SPDX-License-Identifier: MIT
#pragma once
// The sensor checks of the sensor tick (the estimator's output and the samples it was given) and
// what PX4 v1.10 does about each fault where it has a rule.
#include <cstdint>

#include "firmware/app/imu_selection.hpp"
#include "firmware/app/sensor_input.hpp"
#include "shared/estimation/ekf.hpp"
#include "shared/failsafe/airspeed_monitor.hpp"
#include "shared/failsafe/baro_drift_monitor.hpp"
#include "shared/failsafe/bias_shift_monitor.hpp"
#include "shared/failsafe/gate_rejection_monitor.hpp"
#include "shared/failsafe/stuck_value_monitor.hpp"

namespace fw {

/// EKF2 stops GPS aiding after 1 s without a sample and dead reckons; PX4 v1.10's commander
/// declares the global position invalid after COM_POS_FS_DELAY (fixed wing: 5 s) more.
inline constexpr std::uint32_t kGpsNoAidUs = 1'000'000;
inline constexpr std::uint32_t kPosFailsafeDelayUs = 5'000'000;
/// A frozen barometer: within 0.05 m (its noise is some 0.1 m) for 2 s while the GPS height
/// moved 3 m. PX4 v1.10 has no such check (EKF2 would switch the height source).
inline constexpr fc::StuckValueConfig kBaroStuck{0.05F, 3.0F, 2'000'000};

/// The estimator's gate refusing a sensor for 1 s (no sample fused, at least 3 refused): a GPS
/// position jump (5 samples at 5 Hz past EKF2_GPS_P_GATE), a magnetometer offset (20 samples at
/// 20 Hz past EKF2_MAG_GATE). No clean flight refuses a single sample of either, and 1 s is short
/// against EKF2's own answer (the GPS position reset after 14 s without position fusion), so the
/// log has the fault before the reset. PX4 v1.10 has no further rule for either.
inline constexpr fc::GateRejectionConfig kGpsPosRejected{1'000'000, 3};
inline constexpr fc::GateRejectionConfig kMagRejected{1'000'000, 3};
/// A drifting barometer: the residual of baro against GPS height past EKF2_BARO_GATE for 1 s.
inline constexpr fc::BaroDriftConfig kBaroDrift{};
/// The IMU checks. Stale (stuck) gyro or accelerometer: PX4 v1.10's rule, its default count,
/// applied by the IMU voters (fw::ImuSelection).
inline constexpr fc::StaleSampleConfig kImuStale = fc::SensorVoterConfig{}.stale;
/// A bias jump: the estimator's bias estimate leaves its 60 s low-pass by 0.006 rad/s (gyro) or
/// 0.25 m/s^2 (accelerometer) on an axis. Chosen from the clean flights of the rectangle on the
/// estimator (20 seeds, 300 s flights, from 10 s on; EKF2_ACC_B_NOISE 0.067): the largest
/// excursion was 0.0023 rad/s and 0.118 m/s^2, so the thresholds are 2.6 and 2.1 times the noise;
/// an accelerometer bias jump of 0.5 m/s^2 moves the gyro's estimate by at most 0.0045 rad/s,
/// under its threshold.
inline constexpr fc::BiasShiftConfig kGyroBiasShift{0.006F, 60'000'000};
inline constexpr fc::BiasShiftConfig kAccelBiasShift{0.25F, 60'000'000};
/// A gyro bias jump of 0.02 rad/s drags the accelerometer's estimate too (by up to 0.40 m/s^2 on
/// 5 seeds), past its threshold 1.4 to 3.0 s before the gyro's own check fires: an accelerometer
/// shift is the accelerometer's only once the gyro has not shifted for this long after it.
inline constexpr std::uint64_t kAccelBiasConfirmUs = 5'000'000;

/// When each fault was detected (the tick's time, us; 0 = not detected), latched for the flight.
struct SensorFaults {
  std::uint64_t airspeed_us = 0;  ///< aspd_use_inhibit set: the controllers fly without airspeed
  fc::AirspeedFault airspeed = fc::AirspeedFault::None;
  std::uint64_t baro_stuck_us = 0;
  std::uint64_t gps_dead_reckoning_us = 0;  ///< kGpsNoAidUs without a GPS sample
  std::uint64_t gps_lost_us = 0;  ///< global position invalid: the GPS-failure glide flies
  // The gate checks (update_gate_checks) and the baro drift (update_baro_drift).
  std::uint64_t gps_pos_rejected_us = 0;  ///< kGpsPosRejected: a position jump
  std::uint64_t gps_pos_reset_us = 0;     ///< the estimator reset its position to GPS
  std::uint64_t mag_rejected_us = 0;      ///< kMagRejected: an offset
  std::uint64_t baro_drift_us = 0;        ///< kBaroDrift

  // The IMU's (SensorMonitors::update_imu).
  /// PX4's stale data on either IMU (the voter's): failed over to the other IMU, or with one IMU
  /// reported and flown on.
  std::uint64_t gyro_stuck_us = 0;
  std::uint64_t accel_stuck_us = 0;
  std::uint64_t gyro_bias_us = 0;   ///< the estimator's gyro bias estimate jumped
  std::uint64_t accel_bias_us = 0;  ///< the estimator's accelerometer bias estimate jumped

  /// The earliest detection of any check, us (0: none fired).
  std::uint64_t first_us() const {
    std::uint64_t first = 0;
    for (const std::uint64_t at :
         {airspeed_us, baro_stuck_us, gps_dead_reckoning_us, gps_lost_us, gps_pos_rejected_us,
          gps_pos_reset_us, mag_rejected_us, baro_drift_us, gyro_stuck_us, accel_stuck_us,
          gyro_bias_us, accel_bias_us}) {
      if (at != 0U && (first == 0U || at < first)) first = at;
    }
    return first;
  }
};

/// The airspeed monitor (fc::AirspeedMonitor), the baro stuck check, the GPS loss timer, the gate
/// refusals, the GPS position reset and the baro drift check, run
/// once per sensor tick in the air after the estimator. Detection bounds (after the fault's
/// onset, plus one 4 ms tick): airspeed stuck max(2 s, time for the ground speed to move 2 m/s),
/// airspeed test ratio 3 s after it first exceeds 1.0; baro stuck max(2 s, time for the GPS
/// height to move 3 m); GPS dead reckoning 1 s + one GPS period, lost 6 s + one GPS period;
/// gate refusals 1 s after the last fused sample (fc::GateRejectionMonitor: the sample before
/// onset, fused after the estimator's fusion lag), the GPS position reset the estimator's 14 s
/// without position fusion + one GPS period, the baro drift fc::BaroDriftMonitor's.
class SensorMonitors {
 public:
  /// `x`: the estimator's state, whose bias estimates the IMU checks read; `imus`: the IMU
  /// voters, whose stale verdicts they report.
  void update(std::uint64_t now_us, const SensorInput& in, const fc::EkfOutput& e,
              const fc::ekf::State& x, const fc::EkfStatus& s, const ImuSelection& imus);
  /// The estimator's bias states were reset (a new IMU selected): the bias-jump checks that have
  /// not fired restart their references, as after a filter reset.
  void on_imu_bias_reset();

  const SensorFaults& faults() const { return faults_; }
  /// The controllers drop the airspeed (PX4's aspd_use_inhibit).
  bool airspeed_inhibit() const { return airspeed_.use_inhibit(); }
  /// The global position is invalid now (cleared by the next GPS sample).
  bool gps_failed() const { return gps_failed_; }

 private:
  fc::AirspeedMonitor airspeed_{};
  fc::StuckValueMonitor baro_{kBaroStuck};
  /// GPS position and magnetometer refused by the estimator's gate; its GPS position resets.
  void update_gate_checks(std::uint64_t now_us, std::uint32_t dt_us, const fc::EkfStatus& s);
  /// Baro against the GPS height, on each GPS sample.
  void update_baro_drift(std::uint64_t now_us, const SensorInput& in);

  fc::GateRejectionMonitor gps_pos_{kGpsPosRejected};
  fc::GateRejectionMonitor mag_{kMagRejected};
  fc::BaroDriftMonitor baro_drift_{kBaroDrift};
  std::uint32_t pos_resets_ = 0;
  bool checked_in_air_ = false;
  std::uint64_t last_baro_drift_us_ = 0;  ///< the last GPS sample the drift check took
  SensorFaults faults_{};
  std::uint64_t last_us_ = 0;
  std::uint64_t last_gps_us_ = 0;
  float gps_height_m_ = 0.0F;
  bool started_ = false;
  bool gps_seen_ = false;
  bool gps_failed_ = false;

  /// The IMU checks (update(), in the air, on its dt): a stale gyro or accelerometer on either
  /// IMU (the voters' fc::StaleSampleMonitor on each IMU's own samples, before the estimator)
  /// and a bias jump (fc::BiasShiftMonitor on the estimator's bias estimates `x`). PX4 v1.10
  /// reports a stale sensor ("Gyro #0 fail: STALE!") and its voter fails over to the next IMU
  /// (fw::ImuSelection); with one IMU it has nothing to fail over to and flies on the frozen
  /// sample. It has no rule for a bias jump (EKF2 learns the bias): logged with its time, the
  /// flight is unchanged.
  /// A shift of both estimates is the gyro's (its error tilts the attitude, and the
  /// accelerometer's bias state takes up the gravity error): the accelerometer's bias jump is
  /// declared only after kAccelBiasConfirmUs of its shift without the gyro's. Bounds: stale on
  /// the 34th repeat (136 ms after the first frozen sample at the 4 ms tick); a bias jump as
  /// fc::BiasShiftMonitor derives (+ kAccelBiasConfirmUs for the accelerometer).
  void update_imu(std::uint64_t now_us, std::uint32_t dt_us, const ImuSelection& imus,
                  const fc::ekf::State& x, const fc::EkfStatus& s);

 public:
  const fc::BiasShiftMonitor& gyro_bias_monitor() const { return gyro_bias_; }
  const fc::BiasShiftMonitor& accel_bias_monitor() const { return accel_bias_; }

 private:
  fc::BiasShiftMonitor gyro_bias_{kGyroBiasShift};
  fc::BiasShiftMonitor accel_bias_{kAccelBiasShift};
  std::uint64_t accel_shift_us_ = 0;  ///< when accel_bias_ shifted, awaiting kAccelBiasConfirmUs
  std::uint32_t imu_filter_resets_ = 0;
};

}  // namespace fw
