// SPDX-License-Identifier: MIT
#include "shared/plan/geofence.hpp"

#include <cmath>

namespace fc {

std::string_view to_string(FenceError e) {
  switch (e) {
    case FenceError::None:
      return "ok";
    case FenceError::TooManyItems:
      return "too many items for the board (PX4 keeps 63 fence items, 7 rally points)";
    case FenceError::TooFewVertices:
      return "a polygon needs at least 3 vertices";
    case FenceError::NotFinite:
      return "a coordinate or radius is not finite";
    case FenceError::BadRadius:
      return "a circle's radius must be > 0 m";
  }
  return "unknown";
}

FenceError Geofence::add_polygon(bool inclusion, std::span<const FenceVertex> vertices) {
  if (vertices.size() < 3) return FenceError::TooFewVertices;
  if (vertex_count_ + vertices.size() > kMaxFenceItems) return FenceError::TooManyItems;
  for (const FenceVertex& v : vertices) {
    if (!std::isfinite(v.north_m) || !std::isfinite(v.east_m)) return FenceError::NotFinite;
  }
  FenceArea& a = areas_[areas_count_++];
  a.shape = FenceShape::Polygon;
  a.inclusion = inclusion;
  a.first = static_cast<std::uint8_t>(vertex_count_);
  a.count = static_cast<std::uint8_t>(vertices.size());
  a.radius_m = 0.0F;
  for (const FenceVertex& v : vertices) vertices_[vertex_count_++] = v;
  return FenceError::None;
}

FenceError Geofence::add_circle(bool inclusion, FenceVertex centre, float radius_m) {
  if (vertex_count_ + 1 > kMaxFenceItems) return FenceError::TooManyItems;
  if (!std::isfinite(centre.north_m) || !std::isfinite(centre.east_m) || !std::isfinite(radius_m))
    return FenceError::NotFinite;
  if (radius_m <= 0.0F) return FenceError::BadRadius;
  FenceArea& a = areas_[areas_count_++];
  a.shape = FenceShape::Circle;
  a.inclusion = inclusion;
  a.first = static_cast<std::uint8_t>(vertex_count_);
  a.count = 1;
  a.radius_m = radius_m;
  vertices_[vertex_count_++] = centre;
  return FenceError::None;
}

std::size_t Geofence::polygon_count() const {
  std::size_t n = 0;
  for (std::size_t k = 0; k < areas_count_; ++k) n += areas_[k].shape == FenceShape::Polygon;
  return n;
}

bool Geofence::area_contains(std::size_t k, float north_m, float east_m) const {
  const FenceArea& a = areas_[k];
  if (a.shape == FenceShape::Circle) {
    const FenceVertex& c = vertices_[a.first];
    const float dn = north_m - c.north_m;
    const float de = east_m - c.east_m;
    return dn * dn + de * de < a.radius_m * a.radius_m;
  }
  // Crossing-number test (PNPOLY, as PX4's insidePolygon): a ray from the point towards +north
  // crosses the boundary an odd number of times when the point is inside.
  bool inside = false;
  const std::size_t n = a.count;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const FenceVertex& vi = vertices_[a.first + i];
    const FenceVertex& vj = vertices_[a.first + j];
    if ((vi.east_m >= east_m) != (vj.east_m >= east_m) &&
        north_m <= (vj.north_m - vi.north_m) * (east_m - vi.east_m) / (vj.east_m - vi.east_m) +
                       vi.north_m) {
      inside = !inside;
    }
  }
  return inside;
}

bool Geofence::contains(float north_m, float east_m) const {
  bool has_inclusion = false;
  bool in_inclusion = false;
  for (std::size_t k = 0; k < areas_count_; ++k) {
    const bool inside = area_contains(k, north_m, east_m);
    if (!areas_[k].inclusion) {
      if (inside) return false;
      continue;
    }
    has_inclusion = true;
    in_inclusion = in_inclusion || inside;
  }
  return !has_inclusion || in_inclusion;
}

FenceError RallyPoints::add(const RallyPoint& p) {
  if (count_ >= kMaxRallyPoints) return FenceError::TooManyItems;
  if (!std::isfinite(p.north_m) || !std::isfinite(p.east_m) || !std::isfinite(p.alt_m))
    return FenceError::NotFinite;
  points_[count_++] = p;
  return FenceError::None;
}

}  // namespace fc
