// SPDX-License-Identifier: MIT
#pragma once
// Degrees and radians: the one definition of the conversion factors. Parameters, MAVLink fields
// and plan files are in degrees, the flight code in radians.
#include <concepts>
#include <numbers>

namespace fc {

/// The types the factors exist for: float (the target's) and double (host tools, projections).
template <typename T>
concept AngleScalar = std::same_as<T, float> || std::same_as<T, double>;

/// Radians per degree, pi / 180, computed in double and rounded once to T: the float is the one
/// nearest pi / 180.
template <AngleScalar T>
inline constexpr T kDegToRad = static_cast<T>(std::numbers::pi / 180.0);

/// Degrees per radian, 180 / pi, rounded once to T. Rounded from double because the float
/// division 180.0F / pi_v<float> is one ulp low (pi_v<float> is already rounded up).
template <AngleScalar T>
inline constexpr T kRadToDeg = static_cast<T>(180.0 / std::numbers::pi);

// Pinned to the literals the degree parameters, the GCS link's take-off pitch and heading and the
// plan files have been converted with (0.017453292F, 57.2957795F, 0.017453292519943295): other
// bits would move every converted value.
static_assert(kDegToRad<float> == 0.017453292F &&
              kDegToRad<float> == std::numbers::pi_v<float> / 180.0F);
static_assert(kDegToRad<double> == 0.017453292519943295);
static_assert(kRadToDeg<float> == 57.2957795F &&
              kRadToDeg<float> != 180.0F / std::numbers::pi_v<float>);
static_assert(kRadToDeg<double> == 57.29577951308232);

}  // namespace fc
