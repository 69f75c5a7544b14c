// SPDX-License-Identifier: MIT
#pragma once
// Physical ranges of an airframe: what the ODE model can fly and a fixed-wing aircraft can be.
// The airframe loader reports a violation under the file's key path; AircraftModel refuses one,
// so no airframe, however made, reaches an ODE assertion (ODE aborts on a mass or inertia it
// cannot factor, and a centre of pressure at 1e308 m makes every torque infinite).
#include <cstddef>
#include <optional>
#include <string>

#include "sim/physics/airframe.hpp"

namespace sim {

/// Bounds, SI units. Wide enough for anything from a 10 g glider to a 10 t aircraft.
struct AirframeLimits {
  static constexpr std::size_t kMaxSurfaces = 64;
  static constexpr double kMinMassKg = 0.01;
  static constexpr double kMaxMassKg = 10'000.0;
  static constexpr double kMinInertiaKgM2 = 1e-7;  ///< principal moment
  static constexpr double kMaxInertiaKgM2 = 1e6;
  static constexpr double kMaxGyrationRadiusM = 100.0;  ///< sqrt(I / m)
  static constexpr double kMaxOffsetM = 100.0;          ///< any position from the CG, per axis
  static constexpr double kMinLengthM = 1e-3;           ///< chord, contact box side
  static constexpr double kMaxLengthM = 100.0;
  static constexpr double kMinAreaM2 = 1e-5;
  static constexpr double kMaxAreaM2 = 1e4;
  static constexpr double kMaxSlopePerRad = 20.0;  ///< |lift, drag, moment slopes|
  static constexpr double kMaxMomentCoeff = 5.0;   ///< |cm0|
  static constexpr double kMaxServoRateRadS = 1000.0;
  static constexpr double kMinServoRateRadS = 1e-3;
  static constexpr double kMaxRotorRateRadS = 1e5;
  static constexpr double kMaxThrustToWeight = 100.0;  ///< k w_max^2 / (m g)
  static constexpr double kMinTimeConstantS = 1e-4;
  static constexpr double kMaxTimeConstantS = 100.0;
  static constexpr double kMinZeroThrustSpeedMS = 0.1;
  static constexpr double kMaxSpeedMS = 1000.0;  ///< zero-thrust and crash speeds
};

struct AirframeProblem {
  std::string key;      ///< as in the airframe file, e.g. "surfaces[2].cp_frd_m"
  std::string problem;  ///< e.g. "component 0 = 1e+308 m is beyond +-100 m of the CG"
};

/// The first value outside its physical range, or nullopt.
std::optional<AirframeProblem> check_airframe(const Airframe& a);

}  // namespace sim
