// SPDX-License-Identifier: MIT
// Expected values are worked out from the coefficient law with the v1.10 constants written out.
#include "sim/physics/aero_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

sim::SurfaceDef wing() {
  sim::SurfaceDef s;
  s.area_m2 = 0.12;
  s.chord_m = 0.2;
  s.up_frd = {0.0, 0.0, -1.0};
  s.alpha0_rad = 0.05984281113;
  s.cla = 4.752798721;
  s.alpha_stall_rad = 0.3391428111;
  s.cla_stall = -3.85;
  s.cd0 = 0.02;
  s.cda = 0.6417112299;
  s.cda_stall = -0.9233984055;
  s.plate_cl_factor = 0.7;
  s.cl_delta = 0.5;
  s.cd_delta = 0.1;
  s.cm_delta = -0.1;
  return s;
}

TEST(SurfaceCoefficients, AttachedFlowIsLinear) {
  const auto c = sim::surface_coefficients(wing(), 0.1, 0.0);
  EXPECT_NEAR(c.cl, 0.4752798721, 1e-12);
  EXPECT_NEAR(c.cd, 0.02 + 0.06417112299, 1e-12);
  EXPECT_NEAR(c.cm, 0.0, 1e-12);
}

TEST(SurfaceCoefficients, PostStallLineThenFlatPlateFloor) {
  // alpha 0.45: line 4.7528*0.33914 - 3.85*(0.45-0.33914) = 1.18510 > plate 0.7 sin(0.9) = 0.54833
  const double line = 4.752798721 * 0.3391428111 - 3.85 * (0.45 - 0.3391428111);
  EXPECT_NEAR(sim::surface_coefficients(wing(), 0.45, 0.0).cl, line, 1e-9);
  // alpha 0.6: line 0.60744 < plate 0.7 sin(1.2) = 0.65243 -> the plate
  EXPECT_NEAR(sim::surface_coefficients(wing(), 0.6, 0.0).cl, 0.7 * std::sin(1.2), 1e-9);
  // Past stall drag rises to the flat plate: 0.02 + 2 sin^2(0.6) = 0.02 + 0.63768
  EXPECT_NEAR(sim::surface_coefficients(wing(), 0.6, 0.0).cd,
              0.02 + 2.0 * std::pow(std::sin(0.6), 2), 1e-9);
}

TEST(SurfaceCoefficients, BeyondNinetyDegreesIsAFlatPlateInRadians) {
  // 2.5 rad is past pi/2 (the PX4 plugin compared radians with 90 and never got here).
  const auto c = sim::surface_coefficients(wing(), 2.5, 0.0);
  EXPECT_NEAR(c.cl, 0.7 * std::sin(5.0), 1e-9);  // -0.67125: reversed flow lifts the other way
  EXPECT_NEAR(c.cd, 0.02 + 2.0 * std::pow(std::sin(2.5), 2), 1e-9);
  EXPECT_LT(c.cm, 0.0);
}

TEST(SurfaceCoefficients, OddLiftEvenDragOverTheFullCircle) {
  for (double a = 0.05; a < 3.1; a += 0.05) {
    const auto p = sim::surface_coefficients(wing(), a, 0.0);
    const auto n = sim::surface_coefficients(wing(), -a, 0.0);
    EXPECT_NEAR(p.cl, -n.cl, 1e-12) << a;
    EXPECT_NEAR(p.cd, n.cd, 1e-12) << a;
    EXPECT_GT(p.cd, 0.0) << a;
  }
}

TEST(SurfaceCoefficients, ContinuousAtStallAndAtNinetyDegrees) {
  const sim::SurfaceDef s = wing();
  for (double a : {s.alpha_stall_rad, 1.5707963267948966}) {
    const auto lo = sim::surface_coefficients(s, a - 1e-9, 0.0);
    const auto hi = sim::surface_coefficients(s, a + 1e-9, 0.0);
    EXPECT_NEAR(lo.cl, hi.cl, 1e-6) << a;
    EXPECT_NEAR(lo.cd, hi.cd, 1e-2) << a;  // the drag line meets the plate within 0.005 at stall
    EXPECT_NEAR(lo.cm, hi.cm, 1e-6) << a;
  }
}

TEST(SurfaceCoefficients, DeflectionActsOnLiftDragAndMoment) {
  const auto c0 = sim::surface_coefficients(wing(), 0.1, 0.0);
  const auto c1 = sim::surface_coefficients(wing(), 0.1, -0.2);
  EXPECT_NEAR(c1.cl - c0.cl, 0.5 * -0.2, 1e-12);
  EXPECT_NEAR(c1.cd - c0.cd, 0.1 * 0.2, 1e-12);
  EXPECT_NEAR(c1.cm - c0.cm, -0.1 * -0.2, 1e-12);
}

TEST(SurfaceLoad, LevelFlowGivesLiftUpAndDragBack) {
  // v = 15 m/s along x, rho 1.2: q = 135 Pa; alpha = a0 = 0.05984 rad.
  const auto l = sim::surface_load(wing(), {15.0, 0.0, 0.0}, 1.2, 0.0);
  const double qa = 0.5 * 1.2 * 225.0 * 0.12;
  EXPECT_NEAR(l.alpha_rad, 0.05984281113, 1e-12);
  EXPECT_NEAR(l.force_frd.z(), -qa * 4.752798721 * 0.05984281113, 1e-9);
  EXPECT_NEAR(l.force_frd.x(), -qa * (0.02 + 0.6417112299 * 0.05984281113), 1e-9);
  EXPECT_NEAR(l.force_frd.y(), 0.0, 1e-12);
}

TEST(SurfaceLoad, SpanwiseFlowIsRemovedNotTheAlongFlowComponent) {
  // Gazebo classic subtracted (v.span) v instead of (v.span) span; then sideslip changed the lift.
  const auto straight = sim::surface_load(wing(), {15.0, 0.0, 0.0}, 1.2, 0.0);
  const auto slipping = sim::surface_load(wing(), {15.0, 5.0, 0.0}, 1.2, 0.0);
  EXPECT_NEAR((straight.force_frd - slipping.force_frd).norm(), 0.0, 1e-12);
}

TEST(SurfaceLoad, AirFromBelowRaisesAlpha) {
  // Moving down (w > 0, FRD) through still air: the flow meets the wing from below.
  const auto l = sim::surface_load(wing(), {15.0, 0.0, 1.5}, 1.2, 0.0);
  EXPECT_NEAR(l.alpha_rad, std::atan2(1.5, 15.0) + 0.05984281113, 1e-12);
  // Lift is perpendicular to the flow, drag along it.
  const Eigen::Vector3d flow(15.0, 0.0, 1.5);
  const double lift = l.force_frd.dot(Eigen::Vector3d(1.5, 0.0, -15.0).normalized());
  const double drag = -l.force_frd.dot(flow.normalized());
  const double qa = 0.5 * 1.2 * flow.squaredNorm() * 0.12;
  EXPECT_NEAR(lift, qa * 4.752798721 * l.alpha_rad, 1e-9);
  EXPECT_NEAR(drag, qa * (0.02 + 0.6417112299 * l.alpha_rad), 1e-9);
}

TEST(SurfaceLoad, NoFlowNoLoad) {
  const auto l = sim::surface_load(wing(), {0.0, 3.0, 0.0}, 1.2, 0.3);  // purely spanwise
  EXPECT_EQ(l.force_frd.norm(), 0.0);
}

}  // namespace
