// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cmath>

#include "shared/estimation/ekf_config.hpp"

#include "shared/params/param_store.hpp"

namespace fw {

/// Parameter changes for the simulator's airframe (sim/airframes/px4_v1.10_plane.json), applied
/// over the PX4 v1.10 defaults by the HIL images: catapult launch detection on, and this airframe's
/// cruise throttle at FW_AIRSPD_TRIM. SITL applies the same table
/// (sim::sitl::sitl_param_overrides()), so HIL and SITL fly the same application.
inline constexpr std::array<fc::ParamAssignment, 2> kHilParamOverrides{{
    {"LAUN_ALL_ON", 1.0F},
    {"FW_THR_CRUISE", 0.27F},
}};

/// The onboard estimator's settings for the simulator's sensors, what an integrator sets for a
/// board's receivers (SITL sets the same, sim::sitl::ekf_config_for(), checked equal by
/// hil_flight_test): EKF2's defaults with the simulated GPS's latency (EKF2_GPS_DELAY 100 ms), a
/// pitot without latency (EKF2_ASP_DELAY 0) and the declination of the simulated earth field
/// (0.21, 0.01, 0.43) gauss NED (EKF2_MAG_DECL).
inline fc::EkfConfig hil_estimator_config() {
  fc::EkfConfig c;
  c.gps_delay_us = 100'000;
  c.airspeed_delay_us = 0;
  c.mag_declination_rad = std::atan2(0.01F, 0.21F);
  return c;
}

}  // namespace fw
