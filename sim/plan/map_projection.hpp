// SPDX-License-Identifier: MIT
#pragma once

namespace sim {

/// Mean Earth radius PX4 projects with (CONSTANTS_RADIUS_OF_EARTH), m.
inline constexpr double kEarthRadiusM = 6371000.0;

/// Local north/east offset from the projection's reference, m.
struct LocalNorthEast {
  double north_m = 0.0;
  double east_m = 0.0;
};

struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

/// PX4's local map projection (lib/geo map_projection_*): the azimuthal equidistant projection of a
/// sphere of radius kEarthRadiusM about the reference (home). Distances and bearings from the
/// reference are exact on the sphere (the great-circle distance is the local distance), so plans of
/// a few km convert both ways with sub-millimetre error, and a plan drawn in QGroundControl lands
/// where PX4 itself would put it.
///   forward:  cos c = sin p0 sin p + cos p0 cos p cos dl,  k = c / sin c,
///             north = R k (cos p0 sin p - sin p0 cos p cos dl),  east = R k cos p sin dl
///   inverse:  c = |(north, east)| / R,
///             p = asin(cos c sin p0 + (north/R) sin c cos p0 / c),
///             l = l0 + atan2((east/R) sin c, c cos p0 cos c - (north/R) sin p0 sin c)
class MapProjection {
 public:
  /// Reference point; latitude in [-90, 90] (poles excluded by use: their east is undefined), deg.
  MapProjection(double ref_lat_deg, double ref_lon_deg);

  LocalNorthEast project(double lat_deg, double lon_deg) const;
  LatLon reproject(double north_m, double east_m) const;

  double ref_lat_deg() const { return ref_lat_deg_; }
  double ref_lon_deg() const { return ref_lon_deg_; }

 private:
  double ref_lat_deg_;
  double ref_lon_deg_;
  double ref_lat_rad_;
  double ref_lon_rad_;
  double sin_ref_lat_;
  double cos_ref_lat_;
};

}  // namespace sim
