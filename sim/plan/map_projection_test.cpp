// SPDX-License-Identifier: MIT
#include "sim/plan/map_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kHomeLat = 42.359623;
constexpr double kHomeLon = -71.089067;

/// Great-circle distance by the haversine formula (independent of the projection's algebra), m.
double haversine_m(double lat1, double lon1, double lat2, double lon2) {
  const double dphi = (lat2 - lat1) * kDeg;
  const double dl = (lon2 - lon1) * kDeg;
  const double h =
      std::sin(dphi / 2) * std::sin(dphi / 2) +
      std::cos(lat1 * kDeg) * std::cos(lat2 * kDeg) * std::sin(dl / 2) * std::sin(dl / 2);
  return 2.0 * sim::kEarthRadiusM * std::asin(std::sqrt(h));
}

TEST(MapProjection, ReferenceIsTheOrigin) {
  const sim::MapProjection p(kHomeLat, kHomeLon);
  const auto ne = p.project(kHomeLat, kHomeLon);
  EXPECT_EQ(ne.north_m, 0.0);
  EXPECT_EQ(ne.east_m, 0.0);
  const auto ll = p.reproject(0.0, 0.0);
  EXPECT_EQ(ll.lat_deg, kHomeLat);
  EXPECT_EQ(ll.lon_deg, kHomeLon);
}

TEST(MapProjection, MeridianArcIsExact) {
  // Due north, the distance is the arc R * dphi: 0.01 deg = 6371000 * 1.745329e-4 = 1111.949 m.
  const sim::MapProjection p(kHomeLat, kHomeLon);
  const auto ne = p.project(kHomeLat + 0.01, kHomeLon);
  EXPECT_NEAR(ne.north_m, 1111.9492664, 1e-6);
  EXPECT_NEAR(ne.east_m, 0.0, 1e-9);
  // One degree at the equator: 111194.93 m.
  const sim::MapProjection eq(0.0, 0.0);
  EXPECT_NEAR(eq.project(1.0, 0.0).north_m, 111194.9266, 1e-4);
  EXPECT_NEAR(eq.project(0.0, 1.0).east_m, 111194.9266, 1e-4);
}

TEST(MapProjection, DistancesFromHomeAreGreatCircleDistances) {
  const sim::MapProjection p(kHomeLat, kHomeLon);
  // Due east: the parallel's arc is 1111.949 m * cos(42.3596 deg) = 821.658 m; the great circle is
  // a few mm shorter and leaves home slightly north of east (it runs poleward of the parallel).
  const auto e = p.project(kHomeLat, kHomeLon + 0.01);
  EXPECT_NEAR(std::hypot(e.north_m, e.east_m), 821.655, 0.005);
  EXPECT_NEAR(std::hypot(e.north_m, e.east_m),
              haversine_m(kHomeLat, kHomeLon, kHomeLat, kHomeLon + 0.01), 1e-6);
  EXPECT_GT(e.north_m, 0.0);
  EXPECT_LT(e.north_m, 0.1);
  for (auto [dlat, dlon] : {std::pair{0.02, 0.03}, std::pair{-0.05, 0.01}, std::pair{0.3, -0.4}}) {
    const auto ne = p.project(kHomeLat + dlat, kHomeLon + dlon);
    const double want = haversine_m(kHomeLat, kHomeLon, kHomeLat + dlat, kHomeLon + dlon);
    EXPECT_NEAR(std::hypot(ne.north_m, ne.east_m), want, 1e-6 * want) << dlat << ", " << dlon;
  }
}

TEST(MapProjection, RoundTrip) {
  const sim::MapProjection p(kHomeLat, kHomeLon);
  for (auto [n, e] :
       {std::pair{2560.0, -1280.0}, std::pair{-300.0, 40.0}, std::pair{50000.0, 30000.0}}) {
    const auto ll = p.reproject(n, e);
    const auto back = p.project(ll.lat_deg, ll.lon_deg);
    EXPECT_NEAR(back.north_m, n, 1e-6);
    EXPECT_NEAR(back.east_m, e, 1e-6);
  }
  const auto ll = p.reproject(1111.9492664, 0.0);
  EXPECT_NEAR(ll.lat_deg, kHomeLat + 0.01, 1e-10);
  EXPECT_NEAR(ll.lon_deg, kHomeLon, 1e-10);
}

}  // namespace
