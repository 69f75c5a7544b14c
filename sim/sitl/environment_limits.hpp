// SPDX-License-Identifier: MIT
#pragma once

namespace sim::sitl {

/// The environments a flight can be asked to fly in, for every command that takes them.
/// Dryden W20 up to "severe" (45 kt, MIL-HDBK-1797's severe turbulence at 20 ft).
inline constexpr double kMaxTurbulenceW20_m_s = 23.0;
/// Steady wind up to the airframe's FW_AIRSPD_MAX default (20 m/s): a stronger wind than the
/// plane can fly is not a mission, it is the plane blown away.
inline constexpr double kMaxWind_m_s = 20.0;

}  // namespace sim::sitl
