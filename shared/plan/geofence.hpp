// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace fc {

/// A point of a fence or a rally point, m from home (north, east), as the mission items.
struct FenceVertex {
  float north_m = 0.0F;
  float east_m = 0.0F;
};

/// PX4 v1.10's storage limits (the MAVLink mission protocol's fence and rally lists): a polygon
/// of n vertices is n fence items, a circle is one.
inline constexpr std::size_t kMaxFenceItems = 63;
inline constexpr std::size_t kMaxRallyPoints = 7;

enum class FenceShape : std::uint8_t { Polygon, Circle };

/// One area of a fence: a polygon (its vertices in Geofence's vertex list) or a circle.
struct FenceArea {
  FenceShape shape = FenceShape::Polygon;
  bool inclusion = true;   ///< the vehicle must stay inside (else outside)
  std::uint8_t first = 0;  ///< polygon: index of its first vertex
  std::uint8_t count = 0;  ///< polygon: vertices; circle: 1 (its centre)
  float radius_m = 0.0F;   ///< circle only
};

enum class FenceError : std::uint8_t {
  None,
  TooManyItems,    ///< more than kMaxFenceItems fence items
  TooFewVertices,  ///< a polygon of fewer than 3 vertices
  NotFinite,       ///< a coordinate or radius is NaN or infinite
  BadRadius,       ///< a circle's radius <= 0
};
std::string_view to_string(FenceError e);

/// Geofence areas in the local frame of home (fixed capacity, no heap). The breach rule is PX4's
/// (navigator geofence): a position is inside the fence when it is inside at least one inclusion
/// area (if there is any) and outside every exclusion area; an empty fence contains everything.
class Geofence {
 public:
  /// Adds a polygon (at least 3 vertices, not self-intersecting, as PX4 requires); nothing is
  /// added on an error.
  FenceError add_polygon(bool inclusion, std::span<const FenceVertex> vertices);
  FenceError add_circle(bool inclusion, FenceVertex centre, float radius_m);
  void clear() {
    areas_count_ = 0;
    vertex_count_ = 0;
  }

  std::size_t area_count() const { return areas_count_; }
  const FenceArea& area(std::size_t k) const { return areas_[k]; }
  /// Polygon vertices and circle centres, in order: the fence items as MAVLink numbers them.
  std::size_t item_count() const { return vertex_count_; }
  const FenceVertex& vertex(std::size_t k) const { return vertices_[k]; }
  std::size_t polygon_count() const;
  std::size_t circle_count() const { return areas_count_ - polygon_count(); }
  bool empty() const { return areas_count_ == 0; }

  /// Inside some inclusion area (when there is one) and outside every exclusion one (PX4's rule:
  /// inclusion areas are a union).
  bool contains(float north_m, float east_m) const;
  /// Whether one area contains the point (a polygon's edges by PX4's crossing test).
  bool area_contains(std::size_t k, float north_m, float east_m) const;

 private:
  std::array<FenceArea, kMaxFenceItems> areas_{};
  std::array<FenceVertex, kMaxFenceItems> vertices_{};
  std::size_t areas_count_ = 0;
  std::size_t vertex_count_ = 0;
};

/// A rally point: m from home, altitude m above home.
struct RallyPoint {
  float north_m = 0.0F;
  float east_m = 0.0F;
  float alt_m = 0.0F;
};

/// Rally points (fixed capacity). PX4 v1.10's fixed-wing return (RTL_TYPE 1) does not fly to
/// them: they are kept and reported.
class RallyPoints {
 public:
  FenceError add(const RallyPoint& p);  ///< TooManyItems past kMaxRallyPoints, NotFinite
  void clear() { count_ = 0; }
  std::size_t count() const { return count_; }
  const RallyPoint& point(std::size_t k) const { return points_[k]; }

 private:
  std::array<RallyPoint, kMaxRallyPoints> points_{};
  std::size_t count_ = 0;
};

}  // namespace fc
