// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <cmath>

namespace sim {

/// International Standard Atmosphere, troposphere (0..11 km), sea-level standard day.
struct Atmosphere {
  static constexpr double kSeaLevelPressurePa = 101325.0;
  static constexpr double kSeaLevelTemperatureK = 288.15;
  static constexpr double kSeaLevelDensity = 1.225;  ///< kg/m^3
  static constexpr double kLapseRateKPerM = 0.0065;
  static constexpr double kGasConstant = 287.053;  ///< J/(kg K), dry air
  static constexpr double kGravity = 9.80665;      ///< m/s^2

  /// Temperature at a geopotential altitude above mean sea level, K.
  static double temperature_k(double alt_msl_m) {
    const double h = std::clamp(alt_msl_m, -500.0, 11000.0);
    return kSeaLevelTemperatureK - kLapseRateKPerM * h;
  }
  /// Static pressure, Pa.
  static double pressure_pa(double alt_msl_m) {
    const double ratio = temperature_k(alt_msl_m) / kSeaLevelTemperatureK;
    return kSeaLevelPressurePa * std::pow(ratio, kGravity / (kGasConstant * kLapseRateKPerM));
  }
  /// Density, kg/m^3.
  static double density(double alt_msl_m) {
    return pressure_pa(alt_msl_m) / (kGasConstant * temperature_k(alt_msl_m));
  }
};

}  // namespace sim
