// SPDX-License-Identifier: MIT
#pragma once
#include <string_view>

#include "shared/control/attitude_config.hpp"
#include "shared/control/mixer_config.hpp"
#include "shared/control/position_controller.hpp"
#include "shared/estimation/ekf_config.hpp"
#include "shared/failsafe/failsafe_config.hpp"
#include "shared/failsafe/gps_failure_params.hpp"
#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_table.hpp"
#include "shared/params/param_store.hpp"
#include "shared/plan/geofence_params.hpp"
#include "shared/rcac/rcac_attitude_config.hpp"

namespace fw {

/// Everything the flight application needs, in SI units, read from the parameters once.
struct AppConfig {
  fc::AttitudeConfig attitude{};
  fc::MixerConfig mixer{};
  fc::PwmConfig pwm{};
  fc::PositionControllerConfig position{};
  fc::FailureConfig failure{};
  /// FW_AF_SNS_*: the joint chain over actuators and sensors and the sensor injector (off by
  /// default: the actuator-only chain). A joint chain builds its own table (failure_table unused).
  fc::SensorFailureConfig sensor_failure{};
  fc::FailsafeConfig failsafe{};
  fc::RcacAttitudeConfig rcac{};
  fc::GeofenceConfig geofence{};       ///< GF_ACTION, GF_MAX_HOR_DIST, GF_MAX_VER_DIST
  fc::GpsFailureConfig gps_failure{};  ///< NAV_GPSF_R, NAV_GPSF_P, NAV_GPSF_TR, NAV_GPSF_LT
  /// The onboard estimator (flown on a sensor input): EKF2's defaults, with what the integrator
  /// sets for its sensors (delays, declination); not read from the parameters.
  fc::EkfConfig estimator{};
  /// A user failure table (a host loads it from a file), flown instead of the one FW_AF_TABLE
  /// builds; null = FW_AF_TABLE's. Read once by FlightApp's constructor, which copies it.
  const fc::FailureTable* failure_table = nullptr;
};

/// On failure `param` names the offending parameter and `reason` says what is wrong.
struct AppConfigResult {
  AppConfig config{};
  std::string_view param{};
  std::string_view reason{};
  bool ok() const { return reason.empty(); }
};

/// Reads every module's configuration from `store`; validate-then-use: the first problem wins.
AppConfigResult load_app_config(const fc::ParamStore& store);

}  // namespace fw
