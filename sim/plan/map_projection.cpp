// SPDX-License-Identifier: MIT
#include "sim/plan/map_projection.hpp"

#include <algorithm>
#include <cmath>

#include "shared/core/angle_units.hpp"

namespace sim {

MapProjection::MapProjection(double ref_lat_deg, double ref_lon_deg)
    : ref_lat_deg_(ref_lat_deg),
      ref_lon_deg_(ref_lon_deg),
      ref_lat_rad_(ref_lat_deg * fc::kDegToRad<double>),
      ref_lon_rad_(ref_lon_deg * fc::kDegToRad<double>),
      sin_ref_lat_(std::sin(ref_lat_deg * fc::kDegToRad<double>)),
      cos_ref_lat_(std::cos(ref_lat_deg * fc::kDegToRad<double>)) {}

LocalNorthEast MapProjection::project(double lat_deg, double lon_deg) const {
  const double lat = lat_deg * fc::kDegToRad<double>;
  const double dlon = lon_deg * fc::kDegToRad<double> - ref_lon_rad_;
  const double sin_lat = std::sin(lat);
  const double cos_lat = std::cos(lat);
  const double cos_dlon = std::cos(dlon);
  // Clamp: rounding can push the cosine of the angular distance just past 1.
  const double cos_c =
      std::clamp(sin_ref_lat_ * sin_lat + cos_ref_lat_ * cos_lat * cos_dlon, -1.0, 1.0);
  const double c = std::acos(cos_c);
  const double k = c > 0.0 ? c / std::sin(c) : 1.0;
  return {k * (cos_ref_lat_ * sin_lat - sin_ref_lat_ * cos_lat * cos_dlon) * kEarthRadiusM,
          k * cos_lat * std::sin(dlon) * kEarthRadiusM};
}

LatLon MapProjection::reproject(double north_m, double east_m) const {
  const double x = north_m / kEarthRadiusM;
  const double y = east_m / kEarthRadiusM;
  const double c = std::sqrt(x * x + y * y);
  if (c == 0.0) return {ref_lat_deg_, ref_lon_deg_};
  const double sin_c = std::sin(c);
  const double cos_c = std::cos(c);
  const double lat =
      std::asin(std::clamp(cos_c * sin_ref_lat_ + x * sin_c * cos_ref_lat_ / c, -1.0, 1.0));
  const double lon =
      ref_lon_rad_ + std::atan2(y * sin_c, c * cos_ref_lat_ * cos_c - x * sin_ref_lat_ * sin_c);
  return {lat / fc::kDegToRad<double>,
          std::remainder(lon / fc::kDegToRad<double>, 360.0)};  // longitude in [-180, 180]
}

}  // namespace sim
