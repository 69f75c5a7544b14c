// SPDX-License-Identifier: MIT
#include "sim/physics/aircraft_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/physics/atmosphere.hpp"

namespace {

constexpr double kDt = 0.001;

/// Steps `n` times with constant commands in still air.
void run(sim::AircraftModel& m, const fc::ActuatorCommands& c, int n, std::uint64_t& t_us) {
  for (int k = 0; k < n; ++k) {
    t_us += 1000;
    ASSERT_TRUE(m.step(c, Eigen::Vector3d::Zero(), kDt, t_us));
  }
}

sim::InitialState level(double alt_m, double speed_m_s) {
  sim::InitialState s;
  s.pos_ned = {0.0, 0.0, -alt_m};
  s.vel_ned = {speed_m_s, 0.0, 0.0};
  return s;
}

TEST(AircraftModel, RestsOnTheGround) {
  sim::AircraftModel m(sim::default_airframe());
  std::uint64_t t = 0;
  run(m, {}, 2000, t);
  const auto& s = m.truth();
  EXPECT_NEAR(-s.pos_ned.z(), m.rest_height_m(), 0.01);
  EXPECT_TRUE(s.in_contact);
  EXPECT_NEAR(s.accel_frd.z(), -9.80665, 0.05) << "at rest the IMU feels 1 g up";
  EXPECT_EQ(m.ground_event(), sim::GroundEvent::None)
      << "never airborne: neither landing nor crash";
}

TEST(AircraftModel, HeldItStaysPutUnderIdleThrustReleasedItRollsAway) {
  // A launcher's hold-back: at PX4's FW_THR_IDLE (0.15) the default airframe's thrust beats the
  // skid's friction (it rolls forward at about 0.5 m/s²), which an IMU averaged for alignment
  // takes for a nose-up tilt. Held, it stays where it was placed and its IMU reads rest.
  fc::ActuatorCommands idle{};
  idle[fc::Actuator::Thr] = 0.15F;
  sim::AircraftModel m(sim::default_airframe());
  std::uint64_t t = 0;
  m.set_held(true);
  EXPECT_TRUE(m.held());
  const Eigen::Vector3d start = m.truth().pos_ned;
  run(m, idle, 2000, t);
  const sim::TruthState& held = m.truth();
  EXPECT_LT((held.pos_ned - start).norm(), 1e-4) << "held: it does not move, m";
  EXPECT_LT(held.vel_ned.norm(), 1e-4);
  EXPECT_LT(std::abs(held.accel_frd.x()), 1e-3) << "no forward specific force: rest, m/s²";
  EXPECT_NEAR(held.accel_frd.z(), -sim::Atmosphere::kGravity, 1e-3);
  EXPECT_GT(held.thrust_n, 0.0) << "the motor runs at idle while held";

  m.set_held(false);
  run(m, idle, 2000, t);
  EXPECT_GT(m.truth().pos_ned.x() - start.x(), 0.3) << "released at idle thrust it rolls forward";
  EXPECT_GT(m.truth().accel_frd.x(), 0.2);

  m.set_held(true);
  m.reset(sim::InitialState{});
  EXPECT_FALSE(m.held()) << "a reset releases the hold";
}

TEST(AircraftModel, TheContactBoxIsBackAfterFlyingHigh) {
  // High up the box is detached from the body (ODE would move it every step for nothing); back
  // near the ground, by a reset or by falling, it must collide again at its offset.
  sim::AircraftModel m(sim::default_airframe());
  std::uint64_t t = 0;
  m.reset(level(50.0, 0.0));
  run(m, fc::ActuatorCommands{}, 100, t);
  EXPECT_FALSE(m.truth().in_contact);
  m.reset(sim::InitialState{});
  run(m, fc::ActuatorCommands{}, 500, t);
  EXPECT_NEAR(-m.truth().pos_ned.z(), m.rest_height_m(), 0.01);
  EXPECT_TRUE(m.truth().in_contact);
  // Dropped from 8 m (detached at the start): the box stops it at the ground (a hard contact
  // that tips it over; 3 s of free fall through the ground would end 30 m below it).
  m.reset(level(8.0, 0.0));
  run(m, fc::ActuatorCommands{}, 3000, t);
  EXPECT_GT(-m.truth().pos_ned.z(), -0.05);
  EXPECT_TRUE(m.truth().in_contact);
  EXPECT_EQ(m.ground_event(), sim::GroundEvent::Crash);
}

TEST(AircraftModel, FreeFallFeelsNoSpecificForce) {
  sim::AircraftModel m(sim::default_airframe());
  m.reset(level(500.0, 0.0));
  std::uint64_t t = 0;
  run(m, {}, 20, t);  // 0.02 s: 0.2 m/s, drag ~0.01 N
  EXPECT_NEAR(m.truth().vel_ned.z(), 9.80665 * 0.02, 1e-3);
  EXPECT_NEAR(m.truth().accel_frd.norm(), 0.0, 0.02);
}

TEST(AircraftModel, ActuatorSignsFollowTheProjectConvention) {
  // Positive surface command -> positive FRD body moment (shared/core/actuator.hpp).
  const auto rates_after = [](const fc::ActuatorCommands& c) {
    sim::AircraftModel m(sim::default_airframe());
    m.reset(level(200.0, 15.0));
    std::uint64_t t = 0;
    run(m, c, 200, t);
    return std::pair{m.truth().rates_frd, m.truth().accel_frd};
  };
  const auto [w0, a0] = rates_after({});
  const auto bump = [&](fc::Actuator a, float v) {
    fc::ActuatorCommands c{};
    c[a] = v;
    return rates_after(c);
  };
  EXPECT_GT(bump(fc::Actuator::AilL, 0.5F).first.x() - w0.x(), 0.1);
  EXPECT_GT(bump(fc::Actuator::AilR, 0.5F).first.x() - w0.x(), 0.1);
  EXPECT_GT(bump(fc::Actuator::Ele, 0.5F).first.y() - w0.y(), 0.1);
  EXPECT_GT(bump(fc::Actuator::Rud, 0.5F).first.z() - w0.z(), 0.05);
  EXPECT_GT(bump(fc::Actuator::Thr, 1.0F).second.x() - a0.x(), 5.0);
}

TEST(AircraftModel, RollRateIsDampedByTheWings) {
  // Released with a roll rate and neutral surfaces, the rate decays (no ODE damping is set).
  sim::AircraftModel m(sim::default_airframe());
  sim::InitialState s = level(200.0, 15.0);
  s.rates_frd = {1.0, 0.0, 0.0};
  m.reset(s);
  std::uint64_t t = 0;
  run(m, {}, 500, t);
  // Wing strip theory: Lp = -rho V cla A y^2 = -1.2 * 15 * 4.75 * 0.12 * 0.09 * ... -> tau ~ 0.2 s
  EXPECT_LT(std::abs(m.truth().rates_frd.x()), 0.2);
}

TEST(AircraftModel, GlideMatchesThePolars) {
  // Hand calculation of the steady glide with neutral surfaces, motor off, from the polars:
  // air along (cos a, 0, sin a) in FRD; lift direction (sin a, 0, -cos a), drag (-cos a, 0, -sin
  // a). Wings (a0 0.05984, cp x -0.05 z -0.05, 2 x 0.12 m^2), tail (a0 -0.2, cp x -0.5, 0.01 m^2),
  // fin (0.02 m^2 at x -0.5 z -0.05, sees only the x component of the flow: drag cd0 only).
  // CL = 4.7528 (a + a0), CD = 0.02 + 0.6417 |a + a0|. Trim: pitching moment about the CG = 0.
  struct Force {
    double fx, fz, my;
  };
  const auto forces = [](double a) {  // per unit dynamic pressure
    const double ca = std::cos(a), sa = std::sin(a);
    Force f{0, 0, 0};
    const auto add = [&](double area, double a0, double x, double z) {
      const double al = a + a0;
      const double cl = 4.752798721 * al, cd = 0.02 + 0.6417112299 * std::abs(al);
      const double fx = area * (cl * sa - cd * ca), fz = area * (-cl * ca - cd * sa);
      f.fx += fx;
      f.fz += fz;
      f.my += z * fx - x * fz;
    };
    add(0.24, 0.05984281113, -0.05, -0.05);
    add(0.01, -0.2, -0.5, 0.0);
    const double fin = -0.02 * 0.02 * ca * ca;  // drag along -x at (V cos a)^2
    f.fx += fin;
    f.my += -0.05 * fin;
    return f;
  };
  double lo = -0.1, hi = 0.2;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (forces(mid).my > 0.0 ? lo : hi) = mid;  // nose-up moment below trim (statically stable)
  }
  const double alpha_trim = 0.5 * (lo + hi);
  const Force f = forces(alpha_trim);
  const double ca = std::cos(alpha_trim), sa = std::sin(alpha_trim);
  const double lift = f.fx * sa - f.fz * ca;   // along (sin a, 0, -cos a)
  const double drag = -f.fx * ca - f.fz * sa;  // along -(cos a, 0, sin a)
  const double glide_ratio = lift / drag;
  const double q = 1.5 * 9.80665 / std::hypot(lift, drag);
  const double gamma = std::atan(1.0 / glide_ratio);

  sim::AircraftModel m(sim::default_airframe());
  sim::InitialState s;
  s.pos_ned = {0.0, 0.0, -400.0};
  s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(alpha_trim - gamma, Eigen::Vector3d::UnitY()));
  const double v0 = std::sqrt(2.0 * q / sim::Atmosphere::density(400.0));
  s.vel_ned = {v0 * std::cos(gamma), 0.0, v0 * std::sin(gamma)};
  m.reset(s);
  std::uint64_t t = 0;
  run(m, {}, 30'000, t);
  const auto& tr = m.truth();
  const double sim_ratio = std::hypot(tr.vel_ned.x(), tr.vel_ned.y()) / tr.vel_ned.z();
  const double v_expected = std::sqrt(2.0 * q / tr.density);
  std::printf(
      "glide: alpha %.5f rad (polars %.5f), L/D %.4f (polars %.4f), TAS %.3f m/s (polars %.3f)\n",
      tr.alpha_rad, alpha_trim, sim_ratio, glide_ratio, tr.airspeed_tas, v_expected);
  EXPECT_NEAR(tr.alpha_rad / alpha_trim, 1.0, 0.03)
      << "alpha " << tr.alpha_rad << " vs " << alpha_trim;
  EXPECT_NEAR(sim_ratio / glide_ratio, 1.0, 0.03) << "L/D " << sim_ratio << " vs " << glide_ratio;
  EXPECT_NEAR(tr.airspeed_tas / v_expected, 1.0, 0.03) << tr.airspeed_tas << " vs " << v_expected;
}

TEST(AircraftModel, GentleContactIsATouchdownHardContactIsACrash) {
  {
    sim::AircraftModel m(sim::default_airframe());
    m.reset(level(1.15, 0.0));  // falls ~1.05 m: 4.5 m/s < 5 m/s
    std::uint64_t t = 0;
    for (int k = 0; k < 1000 && m.ground_event() == sim::GroundEvent::None; ++k) run(m, {}, 1, t);
    EXPECT_EQ(m.ground_event(), sim::GroundEvent::Touchdown);
  }
  {
    sim::AircraftModel m(sim::default_airframe());
    sim::InitialState s = level(20.0, 15.0);
    s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(-0.8, Eigen::Vector3d::UnitY()));
    s.vel_ned = {12.0, 0.0, 12.0};
    m.reset(s);
    std::uint64_t t = 0;
    for (int k = 0; k < 5000 && m.ground_event() == sim::GroundEvent::None; ++k) run(m, {}, 1, t);
    EXPECT_EQ(m.ground_event(), sim::GroundEvent::Crash);
    EXPECT_TRUE(m.truth().pos_ned.allFinite());
  }
}

/// Released 1 m above the ground sinking 1.2 m/s at `speed_m_s`, the nose `nose_down_rad` under the
/// flight path (a fast glide needs a negative angle of attack to keep sinking), banked.
sim::GroundContact contact_of(double speed_m_s, double bank_rad, double nose_down_rad,
                              float elevator, sim::GroundEvent& event) {
  sim::AircraftModel m(sim::default_airframe());
  sim::InitialState s = level(m.rest_height_m() + 1.0, speed_m_s);
  const double gamma = std::atan2(1.2, speed_m_s);
  s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(-gamma - nose_down_rad, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(bank_rad, Eigen::Vector3d::UnitX()));
  s.vel_ned = {speed_m_s, 0.0, 1.2};
  m.reset(s);
  std::uint64_t t = 0;
  fc::ActuatorCommands c{};
  c.value[fc::index_of(fc::Actuator::Ele)] = elevator;
  for (int k = 0; k < 5000 && m.ground_event() == sim::GroundEvent::None; ++k) run(m, c, 1, t);
  event = m.ground_event();
  return m.ground_contact();
}

// A contact sinking slowly is a landing only as fast over the ground and as level as a landing:
// measured landings touch at 5.6-17.6 m/s over the ground and at most 10 deg of bank (the
// airframe README); the bounds are 20 m/s and 20 deg.
TEST(AircraftModel, AFastOrBankedContactIsACrashEvenSinkingSlowly) {
  sim::GroundEvent e = sim::GroundEvent::None;
  sim::GroundContact g = contact_of(13.0, 0.05, 0.0, 0.0F, e);
  std::printf("landing-like: %.1f m/s, sink %.2f m/s, bank %.1f deg\n", g.ground_speed_m_s,
              g.sink_m_s, g.bank_rad * 57.29578);
  EXPECT_EQ(e, sim::GroundEvent::Touchdown);
  EXPECT_LE(g.sink_m_s, 2.0);

  g = contact_of(26.0, 0.0, 0.05, -0.5F, e);  // a fast glide into the ground
  std::printf("fast glide: %.1f m/s, sink %.2f m/s, bank %.1f deg\n", g.ground_speed_m_s,
              g.sink_m_s, g.bank_rad * 57.29578);
  EXPECT_GT(g.ground_speed_m_s, 20.0);
  EXPECT_LE(g.sink_m_s, 2.0);  // the sink rate alone would call it a landing
  EXPECT_EQ(e, sim::GroundEvent::Crash);

  g = contact_of(13.0, 0.52, 0.0, 0.0F, e);  // 30 deg of bank: a wing tip first
  std::printf("banked: %.1f m/s, sink %.2f m/s, bank %.1f deg\n", g.ground_speed_m_s, g.sink_m_s,
              g.bank_rad * 57.29578);
  EXPECT_GT(g.bank_rad, 0.35);
  EXPECT_LT(g.tilt_rad, 0.8);  // the tilt bound alone would call it a landing
  EXPECT_EQ(e, sim::GroundEvent::Crash);
}

TEST(AircraftModel, NonFiniteStateIsAFaultNotANaN) {
  sim::AircraftModel m(sim::default_airframe());
  m.reset(level(100.0, 15.0));
  m.set_external_force_frd({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0});
  EXPECT_FALSE(m.step({}, Eigen::Vector3d::Zero(), kDt, 1000));
  EXPECT_TRUE(m.faulted());
  EXPECT_TRUE(m.truth().pos_ned.allFinite());
  EXPECT_TRUE(m.truth().vel_ned.allFinite());
  EXPECT_FALSE(m.step({}, Eigen::Vector3d::Zero(), kDt, 2000)) << "stays stopped";
}

TEST(AircraftModel, NonFiniteCommandsAreIgnored) {
  sim::AircraftModel m(sim::default_airframe());
  m.reset(level(100.0, 15.0));
  fc::ActuatorCommands c{};
  c.value.fill(std::numeric_limits<float>::quiet_NaN());
  std::uint64_t t = 0;
  run(m, c, 100, t);
  EXPECT_TRUE(m.truth().pos_ned.allFinite());
}

TEST(AircraftModel, NonFiniteLoadsNeverReachOde) {
  // A NaN wind or force is refused before ODE gets it, counted, and the model stops.
  sim::AircraftModel m(sim::default_airframe());
  m.reset(level(100.0, 15.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(m.step({}, Eigen::Vector3d(nan, 0.0, 0.0), kDt, 1000));
  EXPECT_TRUE(m.faulted());
  EXPECT_EQ(m.nonfinite_loads(), 1U);
  EXPECT_EQ(m.nonfinite_states(), 0U);
  EXPECT_TRUE(m.truth().pos_ned.allFinite());

  sim::AircraftModel inf(sim::default_airframe());
  inf.reset(level(100.0, 15.0));
  inf.set_external_force_frd({std::numeric_limits<double>::infinity(), 0.0, 0.0});
  EXPECT_FALSE(inf.step({}, Eigen::Vector3d::Zero(), kDt, 1000));
  EXPECT_EQ(inf.nonfinite_loads(), 1U);
}

TEST(AircraftModel, RefusesAirframesOutsideThePhysicalRanges) {
  // Made in code, not loaded: the model checks too, so nothing reaches an ODE assertion.
  sim::Airframe a = sim::default_airframe();
  a.mass_kg = 1e-300;
  EXPECT_THROW(sim::AircraftModel{a}, std::invalid_argument);
  a = sim::default_airframe();
  a.ixx = a.iyy = a.izz = 1e-300;
  EXPECT_THROW(sim::AircraftModel{a}, std::invalid_argument);
  a = sim::default_airframe();
  a.surfaces[0].cp_frd.x() = 1e308;
  try {
    sim::AircraftModel m(a);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "airframe 'px4_v1.10_plane': surfaces[0].cp_frd_m: component 0 = 1e+308 m is beyond "
        "+-100 m of the CG");
  }
  sim::AircraftModel ok(sim::default_airframe());
  sim::InitialState s = level(100.0, 15.0);
  s.vel_ned.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ok.reset(s), std::invalid_argument);
}

}  // namespace

namespace {

TEST(AircraftModel, ReportedAnglesWithinTheirBoundOfTheExactOnes) {
  // alpha and beta come from the flight code's float arctangent: compare them with libm's double
  // angles of the same air velocity over three seconds of a tumbling flight.
  sim::AircraftModel m(sim::default_airframe());
  sim::InitialState s;
  s.pos_ned = {0.0, 0.0, -500.0};
  s.vel_ned = {12.0, -4.0, 6.0};
  s.rates_frd = {3.0, -2.0, 1.5};
  m.reset(s);
  const Eigen::Vector3d wind(3.0, -1.0, 0.5);
  double worst = 0.0;
  for (int k = 1; k <= 3000; ++k) {
    ASSERT_TRUE(m.step({}, wind, kDt, static_cast<std::uint64_t>(k) * 1000));
    const sim::TruthState& t = m.truth();
    const Eigen::Vector3d v = t.q_nb.conjugate() * (t.vel_ned - t.wind_ned);
    worst = std::max(worst, std::abs(t.alpha_rad - std::atan2(v.z(), v.x())));
    worst = std::max(worst, std::abs(t.beta_rad - std::asin(v.y() / v.norm())));
  }
  std::printf("reported alpha/beta: worst error %.3g rad\n", worst);
  EXPECT_LT(worst, sim::AircraftModel::kReportedAngleErrorRad);
}

}  // namespace
