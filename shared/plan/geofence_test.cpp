// SPDX-License-Identifier: MIT
#include "shared/plan/geofence.hpp"

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <vector>

#include "shared/params/param_store.hpp"
#include "shared/plan/geofence_monitor.hpp"
#include "shared/plan/geofence_params.hpp"

namespace {

// A 200 m square north-east of home.
constexpr std::array<fc::FenceVertex, 4> kSquare{{{0, 0}, {200, 0}, {200, 200}, {0, 200}}};

TEST(Geofence, EmptyFenceContainsEverything) {
  const fc::Geofence f;
  EXPECT_TRUE(f.empty());
  EXPECT_TRUE(f.contains(1e5F, -1e5F));
}

TEST(Geofence, InclusionPolygonAndCircle) {
  fc::Geofence f;
  ASSERT_EQ(f.add_polygon(true, kSquare), fc::FenceError::None);
  EXPECT_TRUE(f.contains(100, 100));
  EXPECT_FALSE(f.contains(250, 100));
  EXPECT_FALSE(f.contains(100, -1));
  // A concave L: the notch is outside.
  fc::Geofence l;
  const std::array<fc::FenceVertex, 6> ell{
      {{0, 0}, {200, 0}, {200, 100}, {100, 100}, {100, 200}, {0, 200}}};
  ASSERT_EQ(l.add_polygon(true, ell), fc::FenceError::None);
  EXPECT_TRUE(l.contains(50, 150));
  EXPECT_TRUE(l.contains(150, 50));
  EXPECT_FALSE(l.contains(150, 150));
  // Inclusion areas are a union: the square and a circle that overlaps half of it.
  ASSERT_EQ(f.add_circle(true, {0, 100}, 100), fc::FenceError::None);
  EXPECT_TRUE(f.contains(50, 100));    // in both
  EXPECT_TRUE(f.contains(150, 100));   // in the square, outside the circle
  EXPECT_TRUE(f.contains(-50, 100));   // in the circle, south of the square
  EXPECT_FALSE(f.contains(-50, 250));  // in neither
  EXPECT_EQ(f.polygon_count(), 1U);
  EXPECT_EQ(f.circle_count(), 1U);
  EXPECT_EQ(f.item_count(), 5U);
}

TEST(Geofence, ExclusionAreas) {
  fc::Geofence f;
  ASSERT_EQ(f.add_circle(false, {500, 0}, 50), fc::FenceError::None);
  EXPECT_TRUE(f.contains(0, 0));
  EXPECT_FALSE(f.contains(520, 10));
  ASSERT_EQ(f.add_polygon(false, kSquare), fc::FenceError::None);
  EXPECT_FALSE(f.contains(100, 100));
  EXPECT_TRUE(f.contains(-100, 100));
}

TEST(Geofence, RefusesBadAreasAndKeepsTheBoardLimits) {
  fc::Geofence f;
  const std::array<fc::FenceVertex, 2> two{{{0, 0}, {1, 1}}};
  EXPECT_EQ(f.add_polygon(true, two), fc::FenceError::TooFewVertices);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::array<fc::FenceVertex, 3> bad{{{0, 0}, {nan, 1}, {1, 0}}};
  EXPECT_EQ(f.add_polygon(true, bad), fc::FenceError::NotFinite);
  EXPECT_EQ(f.add_circle(true, {0, 0}, 0.0F), fc::FenceError::BadRadius);
  EXPECT_EQ(f.add_circle(true, {0, 0}, -5.0F), fc::FenceError::BadRadius);
  EXPECT_EQ(f.add_circle(true, {0, 0}, std::numeric_limits<float>::infinity()),
            fc::FenceError::NotFinite);
  EXPECT_TRUE(f.empty());
  std::vector<fc::FenceVertex> sixty(60, {0, 0});
  for (std::size_t k = 0; k < sixty.size(); ++k)
    sixty[k] = {static_cast<float>(k % 2), static_cast<float>(k)};
  ASSERT_EQ(f.add_polygon(true, sixty), fc::FenceError::None);
  EXPECT_EQ(f.add_polygon(true, kSquare), fc::FenceError::TooManyItems);  // 64 > 63
  for (int k = 0; k < 3; ++k) EXPECT_EQ(f.add_circle(false, {0, 0}, 1), fc::FenceError::None);
  EXPECT_EQ(f.add_circle(false, {0, 0}, 1), fc::FenceError::TooManyItems);
  EXPECT_EQ(f.item_count(), fc::kMaxFenceItems);

  fc::RallyPoints r;
  for (std::size_t k = 0; k < fc::kMaxRallyPoints; ++k)
    EXPECT_EQ(r.add({1, 2, 3}), fc::FenceError::None);
  EXPECT_EQ(r.add({1, 2, 3}), fc::FenceError::TooManyItems);
  fc::RallyPoints r2;
  EXPECT_EQ(r2.add({nan, 0, 0}), fc::FenceError::NotFinite);
}

TEST(GeofenceCheck, DistanceAndHeightLimitsFromHome) {
  const fc::Geofence none;
  fc::GeofenceConfig c;
  EXPECT_FALSE(fc::geofence_breached(none, c, 5000, 5000, 900));  // limits off
  c.max_hor_dist_m = 1000;
  EXPECT_FALSE(fc::geofence_breached(none, c, 600, 700, 50));  // 922 m
  EXPECT_TRUE(fc::geofence_breached(none, c, 600, 900, 50));   // 1082 m
  c.max_ver_dist_m = 120;
  EXPECT_FALSE(fc::geofence_breached(none, c, 0, 0, 119));
  EXPECT_TRUE(fc::geofence_breached(none, c, 0, 0, 120));
}

TEST(GeofenceMonitor, ChecksEvery200msAndCountsEachBreach) {
  fc::Geofence f;
  ASSERT_EQ(f.add_polygon(true, kSquare), fc::FenceError::None);
  fc::GeofenceConfig c;  // warn
  fc::GeofenceMonitor m;
  EXPECT_TRUE(m.update(0, f, c, 100, 100, 50).checked);
  EXPECT_FALSE(m.update(100'000, f, c, 300, 100, 50).checked);  // not due yet
  auto r = m.update(200'000, f, c, 300, 100, 50);
  EXPECT_TRUE(r.checked);
  EXPECT_TRUE(r.breach_started);
  EXPECT_TRUE(m.violated());
  EXPECT_FALSE(m.update(400'000, f, c, 300, 100, 50).breach_started);  // still out: one breach
  EXPECT_FALSE(m.update(600'000, f, c, 100, 100, 50).breach_started);
  EXPECT_FALSE(m.violated());
  EXPECT_TRUE(m.update(800'000, f, c, 100, 300, 50).breach_started);
  EXPECT_EQ(m.breaches(), 2U);
  EXPECT_EQ(m.last_breach_us(), 800'000U);
  // GF_ACTION 0: PX4 v1.10 does not check at all.
  c.action = fc::GeofenceAction::None;
  fc::GeofenceMonitor off;
  EXPECT_FALSE(off.update(0, f, c, 300, 300, 50).checked);
  EXPECT_EQ(off.breaches(), 0U);
}

TEST(GeofenceParams, DefaultsAreWarnAndTerminateIsRefused) {
  fc::ParamStore s{fc::kGeofenceParams};
  const auto d = fc::load_geofence_config(s);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.config.action, fc::GeofenceAction::Warn);
  EXPECT_EQ(d.config.max_hor_dist_m, 0.0F);
  EXPECT_EQ(d.config.max_ver_dist_m, 0.0F);
  ASSERT_EQ(s.set("GF_ACTION", 3.0F), fc::ParamError::None);
  EXPECT_EQ(fc::load_geofence_config(s).config.action, fc::GeofenceAction::Return);
  ASSERT_EQ(s.set("GF_ACTION", 4.0F), fc::ParamError::None);
  const auto t = fc::load_geofence_config(s);
  EXPECT_EQ(t.error, fc::GeofenceConfigError::TerminateRefused);
  EXPECT_EQ(t.param, "GF_ACTION");
  EXPECT_NE(fc::to_string(t.error).find("CBRK_FLIGHTTERM"), std::string_view::npos);
}

}  // namespace
