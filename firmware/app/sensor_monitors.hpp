// SPDX-License-Identifier: MIT
#pragma once
// The sensor checks of the sensor tick (the estimator's output and the samples it was given) and
// what PX4 v1.10 does about each fault where it has a rule.
#include <cstdint>

#include "firmware/app/sensor_input.hpp"
#include "shared/estimation/ekf.hpp"
#include "shared/failsafe/airspeed_monitor.hpp"
#include "shared/failsafe/baro_drift_monitor.hpp"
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
  void update(std::uint64_t now_us, const SensorInput& in, const fc::EkfOutput& e,
              const fc::EkfStatus& s);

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
};

}  // namespace fw
