// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "shared/core/angle_units.hpp"

namespace fw {

/// Geodetic fix (MAVLink units) <-> local NED about a home fix, by a small-angle (equirectangular)
/// projection on a sphere of radius R:
///   north = R * (lat - lat0),  east = R * cos(lat0) * (lon - lon0),  down = -(alt - alt0)
/// Within 2 km of home this differs from a WGS-84 geodesic by well under 1 % of the distance, and
/// both ends of the HIL link use this same mapping, so nothing is lost in the round trip beyond the
/// wire quantum (1 degE7 ~ 1.1 cm, 1 mm).
class LocalProjection {
 public:
  static constexpr double kEarthRadiusM = 6'371'000.0;
  static constexpr double kRadPerDegE7 = 1e-7 * fc::kDegToRad<double>;

  struct Fix {
    std::int32_t lat_e7 = 0;  ///< degE7
    std::int32_t lon_e7 = 0;  ///< degE7
    std::int32_t alt_mm = 0;  ///< mm above MSL
  };

  /// Sets home. The scale factors are float so that both directions use the same numbers.
  void set_origin(const Fix& home) {
    home_ = home;
    north_m_per_e7_ = static_cast<float>(kEarthRadiusM * kRadPerDegE7);
    east_m_per_e7_ = static_cast<float>(kEarthRadiusM * kRadPerDegE7 *
                                        std::cos(static_cast<double>(home.lat_e7) * kRadPerDegE7));
    valid_ = true;
  }
  bool has_origin() const { return valid_; }
  const Fix& origin() const { return home_; }

  /// m from home, NED. Integer differences first: they are exact, and small enough for a float.
  Eigen::Vector3f to_ned(const Fix& f) const {
    const auto dlat = static_cast<float>(static_cast<std::int64_t>(f.lat_e7) - home_.lat_e7);
    const auto dlon = static_cast<float>(static_cast<std::int64_t>(f.lon_e7) - home_.lon_e7);
    const auto dalt = static_cast<float>(static_cast<std::int64_t>(f.alt_mm) - home_.alt_mm);
    return {dlat * north_m_per_e7_, dlon * east_m_per_e7_, -dalt * 1e-3F};
  }

  /// The inverse (the simulator's side), rounded to the wire quantum.
  Fix to_fix(const Eigen::Vector3d& ned_m) const {
    Fix f;
    f.lat_e7 = home_.lat_e7 + static_cast<std::int32_t>(
                                  std::lround(ned_m.x() / static_cast<double>(north_m_per_e7_)));
    f.lon_e7 = home_.lon_e7 + static_cast<std::int32_t>(
                                  std::lround(ned_m.y() / static_cast<double>(east_m_per_e7_)));
    f.alt_mm = home_.alt_mm + static_cast<std::int32_t>(std::lround(-ned_m.z() * 1e3));
    return f;
  }

 private:
  Fix home_{};
  float north_m_per_e7_ = 0.0F;  ///< m per degE7 of latitude
  float east_m_per_e7_ = 0.0F;   ///< m per degE7 of longitude at home
  bool valid_ = false;
};

}  // namespace fw
