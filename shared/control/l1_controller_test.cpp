// SPDX-License-Identifier: MIT
// Expected values from PX4 v1.10's L1 laws (ecl_l1_pos_controller.cpp) with the v1.10 defaults:
//   FW_L1_PERIOD 20 s, FW_L1_DAMPING 0.75  =>  L1_ratio = 0.75 * 20 / pi = 15 / pi s,
//   K_L1 = 4 * 0.75^2 = 2.25.  At Vg = 15 m/s: L1 = 225 / pi = 71.6197 m and
//   K_L1 Vg^2 / L1 = 2.25 * Vg / L1_ratio = 2.25 * pi, so a_lat = 2.25 pi sin(eta).
//   Roll = atan(a / g), g = 9.80665.  dt = 0 disables the slew so geometry is checked alone.
#include "shared/control/l1_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kG = 9.80665F;
constexpr float kDeg = kPi / 180.0F;
constexpr float kGain = 2.25F * kPi;  // K_L1 Vg^2 / L1 at any Vg (L1 grows with Vg)

using V2 = Eigen::Vector2f;

fc::L1Controller make() {
  return fc::L1Controller(fc::L1Config{});
}

TEST(L1Controller, OnTrackFlyingAlongIsZero) {
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, 0), V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.lateral_accel(), 0.0F, 1e-6F);
  EXPECT_NEAR(l1.roll_setpoint(), 0.0F, 1e-6F);
  EXPECT_NEAR(l1.l1_distance(), 225.0F / kPi, 1e-3F);
  EXPECT_NEAR(l1.nav_bearing(), 0.0F, 1e-6F);
}

TEST(L1Controller, OffsetLeftOfTrackTurnsRight) {
  // 10 m west of a northbound track. Logged xtrack = AB x AP (PX4's sign, positive right of the
  // track) = (1, 0) x (100, -10) = 1 * -10 - 0 * 100 = -10. eta1 uses AP x AB = +10:
  // sin(eta1) = 10 / (225/pi) = 10 pi/225, eta2 = 0, a = 2.25 pi * 10 pi / 225 = pi^2 / 10.
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, -10), V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.crosstrack_error(), -10.0F, 1e-4F);
  EXPECT_NEAR(l1.lateral_accel(), kPi * kPi / 10.0F, 1e-4F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(kPi * kPi / 10.0F / kG), 1e-5F);
  // nav bearing = track bearing + eta1 = asin(10 pi / 225)
  EXPECT_NEAR(l1.nav_bearing(), std::asin(10.0F * kPi / 225.0F), 1e-5F);
}

TEST(L1Controller, HeadingErrorOnTrack) {
  // On the line heading 30 deg right of it: eta2 = -30 deg, a = 2.25 pi * (-0.5).
  auto l1 = make();
  const V2 v(15.0F * std::cos(30 * kDeg), 15.0F * std::sin(30 * kDeg));
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, 0), v, 0.0F);
  EXPECT_NEAR(l1.bearing_error(), -30 * kDeg, 1e-5F);
  EXPECT_NEAR(l1.lateral_accel(), -0.5F * kGain, 1e-4F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(-0.5F * kGain / kG), 1e-5F);
}

TEST(L1Controller, EtaClampedToNinetyDegrees) {
  // 1000 m left, flying west (away): eta1 = +45 deg (clamped), eta2 = +90 deg -> eta = 90 deg.
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, -1000), V2(0, -15), 0.0F);
  EXPECT_NEAR(l1.bearing_error(), kPi / 2.0F, 1e-5F);
  EXPECT_NEAR(l1.lateral_accel(), kGain, 1e-4F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(kGain / kG), 1e-5F);  // 35.8 deg < FW_R_LIM
}

TEST(L1Controller, BehindAFliesToA) {
  // 200 m behind A and 100 m right: |AP| = 223.6 > L1, along/|AP| = -0.894 < -0.7071.
  // Direction to A: (200, -100)/223.6 = (0.8944, -0.4472); heading north: eta = atan2(-0.4472,
  // 0.8944) = -26.565 deg, a = 2.25 pi * (-0.44721). (The on-segment law would give eta = -45 deg.)
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(-200, 100), V2(15, 0), 0.0F);
  const float s = -1.0F / std::sqrt(5.0F);
  EXPECT_NEAR(l1.bearing_error(), std::asin(s), 1e-5F);
  EXPECT_NEAR(l1.lateral_accel(), kGain * s, 1e-4F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(kGain * s / kG), 1e-5F);
  EXPECT_NEAR(l1.nav_bearing(), std::atan2(-1.0F, 2.0F), 1e-5F);
}

TEST(L1Controller, PastBFliesBackToB) {
  // B = (100, 0), aircraft at (150, 20) heading north: B -> P is (50, 20), 21.8 deg off the
  // track (< 100 deg), so fly to B: to_b = -(50,20)/53.85, eta = atan2(-0.371, -0.928) = -158 deg,
  // clamped to -90 deg: a = -2.25 pi. (The on-segment law would give about -1.97 m/s^2.)
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(100, 0), V2(150, 20), V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.bearing_error(), -kPi / 2.0F, 1e-5F);
  EXPECT_NEAR(l1.lateral_accel(), -kGain, 1e-4F);
  EXPECT_NEAR(l1.nav_bearing(), std::atan2(-20.0F, -50.0F), 1e-5F);
}

TEST(L1Controller, PastBDecidedAtOneHundredDegrees) {
  // The "past B" rule is |angle(BP, AB)| < 100 deg, tested on the cosine: at 99 deg (either side
  // of the track) the aircraft turns back to B, at 101 deg it flies the segment.
  const auto bearing_at = [](float deg) {
    auto l1 = make();
    const float a = deg * kPi / 180.0F;
    const V2 p(100.0F + 50.0F * std::cos(a), 50.0F * std::sin(a));
    l1.navigate_waypoints(V2(0, 0), V2(100, 0), p, V2(15, 0), 0.0F);
    return std::pair{l1.nav_bearing(), std::atan2(-p.y(), 100.0F - p.x())};
  };
  for (const float deg : {99.0F, -99.0F}) {
    const auto [bearing, to_b] = bearing_at(deg);
    EXPECT_NEAR(bearing, to_b, 1e-5F) << deg;
  }
  for (const float deg : {101.0F, -101.0F}) {
    const auto [bearing, to_b] = bearing_at(deg);
    EXPECT_GT(std::fabs(bearing - to_b), 0.1F) << deg;  // the track's bearing (0) plus eta1
  }
}

// Loiter: omega = 2 pi / 20 = pi/10, Kx = omega^2 = 0.098696, Kv = 2 * 0.75 * omega = 0.471239.
constexpr float kOmega = kPi / 10.0F;
constexpr float kKx = kOmega * kOmega;
constexpr float kKv = 1.5F * kOmega;

TEST(L1Controller, LoiterOnCircleIsCentripetal) {
  // On the circle (R 100) flying clockwise at 15 m/s: PD = 0, a = 15^2 / 100 = 2.25.
  auto l1 = make();
  l1.navigate_loiter(V2(0, 0), V2(100, 0), 100.0F, 1, V2(0, 15), 0.0F);
  EXPECT_TRUE(l1.circle_mode());
  EXPECT_NEAR(l1.lateral_accel(), 2.25F, 1e-4F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(2.25F / kG), 1e-5F);
}

TEST(L1Controller, LoiterInsideCircle) {
  // 20 m inside: PD = -20 Kx = -1.97392; centripetal = 225 / max(50, 80) = 2.8125.
  auto l1 = make();
  l1.navigate_loiter(V2(0, 0), V2(80, 0), 100.0F, 1, V2(0, 15), 0.0F);
  const float a = -20.0F * kKx + 225.0F / 80.0F;
  EXPECT_TRUE(l1.circle_mode());
  EXPECT_NEAR(l1.crosstrack_error(), -20.0F, 1e-4F);
  EXPECT_NEAR(l1.lateral_accel(), a, 1e-4F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(a / kG), 1e-5F);
}

TEST(L1Controller, LoiterCounterClockwiseMirrors) {
  // Mirror image: counter-clockwise loiter flown counter-clockwise gives -a.
  auto l1 = make();
  l1.navigate_loiter(V2(0, 0), V2(80, 0), 100.0F, -1, V2(0, -15), 0.0F);
  const float a = -20.0F * kKx + 225.0F / 80.0F;
  EXPECT_NEAR(l1.lateral_accel(), -a, 1e-4F);
}

TEST(L1Controller, LoiterWrongWayInsideDoesNotTurnAway) {
  // Inside, flying counter-clockwise on a clockwise loiter: tangential speed -15 < 0, so the
  // PD term (-1.974) is floored at 0; a = +225/80 = 2.8125 (turn right, towards clockwise).
  auto l1 = make();
  l1.navigate_loiter(V2(0, 0), V2(80, 0), 100.0F, 1, V2(0, -15), 0.0F);
  EXPECT_NEAR(l1.lateral_accel(), 225.0F / 80.0F, 1e-4F);
}

TEST(L1Controller, LoiterOutsideTurningInKeepsCircleLaw) {
  // 10 m outside, velocity (-12, 9): towards the centre 12, tangential 9 (clockwise).
  // Capture: eta = atan2(9, 12), sin = 0.6, a_c = 2.25 pi * 0.6 = 4.24115.
  // Circle: PD = 10 Kx - 12 Kv = -4.66791, centripetal 81 / 110 -> a_circle = -3.93155.
  // PX4 (navigate_loiter) captures only when dir * a_c < dir * a_circle: 4.24 < -3.93 is false,
  // so the circle law flies.
  auto l1 = make();
  l1.navigate_loiter(V2(0, 0), V2(110, 0), 100.0F, 1, V2(-12, 9), 0.0F);
  const float a_circle = 10.0F * kKx - 12.0F * kKv + 81.0F / 110.0F;
  EXPECT_NEAR(a_circle, -3.93155F, 1e-4F);
  EXPECT_TRUE(l1.circle_mode());
  EXPECT_NEAR(l1.lateral_accel(), a_circle, 1e-4F);
  EXPECT_NEAR(l1.bearing_error(), 0.0F, 1e-6F);
}

TEST(L1Controller, LoiterOutsideFlyingAwayUsesCaptureLaw) {
  // 10 m outside, heading straight out, velocity (15, 0): capture eta = atan2(0, -15) = 180 deg,
  // clamped to 90 deg: a_c = 2.25 pi = 7.06858. Circle: PD = 10 Kx + 15 Kv = 8.05555, tangent 0,
  // a_circle = 8.05555. dir * a_c < dir * a_circle (7.07 < 8.06): capture.
  // Then velocity (9, 12) (out 9, clockwise 12): a_c = 2.25 pi again (eta 126.9 deg clamped),
  // a_circle = 10 Kx + 9 Kv + 144 / 110 = 6.53721 < 7.07: circle law.
  auto l1 = make();
  l1.navigate_loiter(V2(0, 0), V2(110, 0), 100.0F, 1, V2(15, 0), 0.0F);
  EXPECT_FALSE(l1.circle_mode());
  EXPECT_NEAR(l1.lateral_accel(), kGain, 1e-4F);
  EXPECT_NEAR(l1.bearing_error(), kPi / 2.0F, 1e-5F);
  l1.navigate_loiter(V2(0, 0), V2(110, 0), 100.0F, 1, V2(9, 12), 0.0F);
  EXPECT_TRUE(l1.circle_mode());
  EXPECT_NEAR(l1.lateral_accel(), 10.0F * kKx + 9.0F * kKv + 144.0F / 110.0F, 1e-4F);
}

TEST(L1Controller, LoiterFarOutsideHeadingInUsesCapture) {
  // 200 m outside heading straight in: capture eta = atan2(0, 15) = 0, a_c = 0; circle
  // a = 200 Kx - 15 Kv = 12.6706.  dir * a_c = 0 < 12.67: PX4 captures, 0 m/s^2, wings level.
  auto l1 = make();
  l1.navigate_loiter(V2(0, 0), V2(300, 0), 100.0F, 1, V2(-15, 0), 0.0F);
  EXPECT_FALSE(l1.circle_mode());
  EXPECT_NEAR(l1.lateral_accel(), 0.0F, 1e-5F);
  EXPECT_NEAR(l1.roll_setpoint(), 0.0F, 1e-6F);
  // Counter-clockwise: a_circle = -12.67, -1 * 0 < -1 * -12.67: capture as well.
  l1.navigate_loiter(V2(0, 0), V2(300, 0), 100.0F, -1, V2(-15, 0), 0.0F);
  EXPECT_FALSE(l1.circle_mode());
  EXPECT_NEAR(l1.lateral_accel(), 0.0F, 1e-5F);
}

TEST(L1Controller, HeadingHold) {
  // omega_h = sqrt(2) pi / 20; a = 2 sin(30 deg) * 15 * omega_h = 15 * 0.222144 = 3.33216.
  auto l1 = make();
  l1.navigate_heading(30 * kDeg, 0.0F, V2(15, 0), 0.0F);
  const float a = 15.0F * std::sqrt(2.0F) * kPi / 20.0F;
  EXPECT_NEAR(l1.lateral_accel(), a, 1e-4F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(a / kG), 1e-5F);
  // Error wraps: heading 350 deg towards 10 deg is +20 deg, not -340.
  l1.navigate_heading(10 * kDeg, 350 * kDeg, V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.bearing_error(), 20 * kDeg, 1e-5F);
}

TEST(L1Controller, HeadingHoldReportsUnclampedErrorAndUpdatesL1Distance) {
  // PX4 navigate_heading: bearing error = wrap(sp - heading) before the +-90 deg clamp;
  // L1 = Vg / omega_h = 15 / (sqrt(2) pi / 20) = 300 / (sqrt(2) pi) = 67.5237 m;
  // a = 2 sin(clamp(150 deg)) Vg omega_h = 2 * 1 * 15 * sqrt(2) pi / 20.
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, 0), V2(30, 0), 0.0F);  // L1 = 143.2 m
  l1.navigate_heading(150 * kDeg, 0.0F, V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.bearing_error(), 150 * kDeg, 1e-5F);
  EXPECT_NEAR(l1.lateral_accel(), 2.0F * 15.0F * std::sqrt(2.0F) * kPi / 20.0F, 1e-4F);
  EXPECT_NEAR(l1.l1_distance(), 300.0F / (std::sqrt(2.0F) * kPi), 1e-3F);
  EXPECT_NEAR(l1.switch_distance(500.0F), 300.0F / (std::sqrt(2.0F) * kPi), 1e-3F);
}

TEST(L1Controller, SinEta1ClampIsPx4Constant) {
  // Far off the track flying along it: sin(eta1) = clamp(xtrack / L1, +-0.7071) (PX4's literal),
  // eta2 = 0, a = 2.25 pi * sin(asin(0.7071)) = 2.25 pi * 0.7071.
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, -500), V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.lateral_accel(), kGain * 0.7071F, 1e-5F);
  EXPECT_NEAR(l1.nav_bearing(), std::asin(0.7071F), 1e-6F);
}

TEST(L1Controller, RollSlewLimited) {
  // Target roll atan(2.25 pi / g) = 0.6245 rad; slew 90 deg/s at dt 0.1 s = 0.15708 rad per step.
  auto l1 = make();
  const float step = 90.0F * kDeg * 0.1F;
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, -1000), V2(0, -15), 0.1F);
  EXPECT_NEAR(l1.roll_setpoint(), step, 1e-6F);
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, -1000), V2(0, -15), 0.1F);
  EXPECT_NEAR(l1.roll_setpoint(), 2.0F * step, 1e-6F);
  for (int i = 0; i < 5; ++i)
    l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, -1000), V2(0, -15), 0.1F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(kGain / kG), 1e-5F);
  // And back down at the same rate.
  l1.navigate_level_flight(0.0F, 0.1F);
  EXPECT_NEAR(l1.roll_setpoint(), std::atan(kGain / kG) - step, 1e-5F);
}

TEST(L1Controller, RollClampedToLimit) {
  fc::L1Config c;
  c.roll_limit_rad = 20 * kDeg;
  fc::L1Controller l1(c);
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, -1000), V2(0, -15), 0.0F);
  EXPECT_NEAR(l1.roll_setpoint(), 20 * kDeg, 1e-6F);
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, 1000), V2(0, 15), 0.0F);
  EXPECT_NEAR(l1.roll_setpoint(), -20 * kDeg, 1e-6F);
}

TEST(L1Controller, SwitchDistanceIsMinOfRadiusAndL1) {
  auto l1 = make();
  l1.navigate_waypoints(V2(0, 0), V2(1000, 0), V2(100, 0), V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.switch_distance(500.0F), 225.0F / kPi, 1e-3F);
  EXPECT_NEAR(l1.switch_distance(30.0F), 30.0F, 1e-6F);
}

TEST(L1Controller, DegenerateSegmentFliesToB) {
  // A == B: the line is aircraft -> B, so heading straight at B gives zero demand.
  auto l1 = make();
  l1.navigate_waypoints(V2(500, 0), V2(500, 0), V2(0, 0), V2(15, 0), 0.0F);
  EXPECT_NEAR(l1.lateral_accel(), 0.0F, 1e-5F);
  EXPECT_TRUE(std::isfinite(l1.roll_setpoint()));
}

// Closed loop on a kinematic plant: roll follows the setpoint at once, psi_dot = g tan(phi) / V.
// Small-deviation L1 is a 2nd-order system with period FW_L1_PERIOD and damping FW_L1_DAMPING:
// overshoot exp(-zeta pi / sqrt(1 - zeta^2)) = exp(-3.56) = 2.8 % of the 50 m offset = 1.4 m.
// After two periods (40 s) the envelope exp(-zeta omega t) = exp(-0.75 * 0.314 * 40) = 8e-5.
TEST(L1Controller, ClosedLoopCapturesLineAsSecondOrder) {
  auto l1 = make();
  Eigen::Vector2f p(0.0F, -50.0F);  // 50 m left of a northbound line
  float psi = 0.0F;
  const float v = 15.0F;
  const float dt = 0.02F;
  float max_xtrack = -1e9F;  // starts at -50 (left of track, PX4 sign); overshoot is positive
  for (int i = 0; i < 3000; ++i) {  // 60 s
    const Eigen::Vector2f vel(v * std::cos(psi), v * std::sin(psi));
    l1.navigate_waypoints(V2(0, 0), V2(5000, 0), p, vel, dt);
    psi += kG * std::tan(l1.roll_setpoint()) / v * dt;
    p += vel * dt;
    max_xtrack = std::max(max_xtrack, l1.crosstrack_error());
    if (i == 2000) {
      EXPECT_LT(std::fabs(l1.crosstrack_error()), 1.0F);  // t = 40 s
    }
  }
  EXPECT_LT(max_xtrack, 3.0F);  // overshoot 1.4 m predicted (+ margin for the large-offset start)
  EXPECT_LT(std::fabs(l1.crosstrack_error()), 0.2F);
}

}  // namespace
