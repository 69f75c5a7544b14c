// SPDX-License-Identifier: MIT
#include "shared/control/l1_controller.hpp"

#include <cmath>
#include <numbers>

#include "shared/core/fast_atan2.hpp"
#include "shared/core/fast_min_max.hpp"
#include "shared/core/sin_cos.hpp"

namespace fc {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kGravity = 9.80665F;  ///< m/s^2
constexpr float kSinEta1Max =
    0.7071F;  ///< PX4's constant: |eta1| <= ~45 deg, capture at most at 45 deg
constexpr float kGroundSpeedMin = 0.1F;  ///< m/s, keeps L1 > 0 when standing still
// The angles come from fc::fast_atan2 / fc::fast_asin / fc::sin_cos (within 4e-7 rad of libm, a
// fraction of the cost on the Cortex-M7): L1 runs them five times per navigation update.

/// z component of the 2-D cross product a x b (north/east): positive when b is clockwise of a.
float cross(const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
  return a.x() * b.y() - a.y() * b.x();
}

float wrap_pi(float a) {
  if (!std::isfinite(a)) return 0.0F;
  while (a > kPi) a -= 2.0F * kPi;
  while (a < -kPi) a += 2.0F * kPi;
  return a;
}

}  // namespace

L1Controller::L1Controller(const L1Config& config) {
  configure(config);
}

void L1Controller::configure(const L1Config& config) {
  config_ = config;
  l1_ratio_ = config_.damping * config_.period_s / kPi;
  k_l1_ = 4.0F * config_.damping * config_.damping;
  heading_omega_ = std::numbers::sqrt2_v<float> * kPi / config_.period_s;
}

void L1Controller::reset(float roll_rad) {
  roll_sp_rad_ = roll_rad;
}

void L1Controller::navigate_waypoints(const Eigen::Vector2f& a_ne, const Eigen::Vector2f& b_ne,
                                      const Eigen::Vector2f& pos_ne, const Eigen::Vector2f& vel_ne,
                                      float dt_s) {
  const float gs = fast_max(vel_ne.norm(), kGroundSpeedMin);
  l1_distance_m_ = l1_ratio_ * gs;

  // A == B (no previous waypoint): fly the line from the aircraft to B.
  // The length is computed once per candidate (normalize() would take it again): ab / |ab| is
  // what normalize() computes, so the same bits.
  Eigen::Vector2f ab = b_ne - a_ne;
  float ab_len = ab.norm();
  if (ab_len < 1.0e-6F) {
    ab = b_ne - pos_ne;
    ab_len = ab.norm();
  }
  if (ab_len < 1.0e-6F) {
    ab = Eigen::Vector2f(1.0F, 0.0F);
    ab_len = 1.0F;
  }
  ab /= ab_len;

  const Eigen::Vector2f a_to_p = pos_ne - a_ne;
  const float dist_a = a_to_p.norm();
  const float along = a_to_p.dot(ab);
  // Logged cross-track error, PX4's sign: AB x AP, positive right of the track. eta1 below uses
  // the opposite sign (AP x AB), as PX4 does.
  crosstrack_error_m_ = cross(ab, a_to_p);
  const float xtrack_left = -crosstrack_error_m_;

  Eigen::Vector2f b_to_p = pos_ne - b_ne;
  const float dist_b = b_to_p.norm();
  b_to_p = dist_b > 1.0e-6F ? Eigen::Vector2f(b_to_p / dist_b) : Eigen::Vector2f(-ab);
  // PX4 tests |atan2(BP x AB, BP . AB)| < 100 deg; both are unit vectors, so that angle is below
  // 100 deg exactly when its cosine BP . AB exceeds cos(100 deg): no arctangent needed.
  constexpr float kCos100Deg = -0.17364818F;
  const bool past_b = b_to_p.dot(ab) > kCos100Deg;

  float eta = 0.0F;
  if (dist_a > l1_distance_m_ && along / fast_max(dist_a, 1.0F) < -kSinEta1Max) {
    // Far behind A: head for A first (bearing from the aircraft to A).
    const Eigen::Vector2f to_a = -a_to_p / dist_a;
    eta = fast_atan2(cross(vel_ne, to_a), vel_ne.dot(to_a));
    nav_bearing_rad_ = fast_atan2(to_a.y(), to_a.x());
  } else if (past_b) {
    // Past B (B lies behind the aircraft relative to the track): turn back to B.
    const Eigen::Vector2f to_b = -b_to_p;
    eta = fast_atan2(cross(vel_ne, to_b), vel_ne.dot(to_b));
    nav_bearing_rad_ = fast_atan2(to_b.y(), to_b.x());
  } else {
    // On the segment: eta2 is the velocity's angle to the track, eta1 the L1 point's.
    const float eta2 = fast_atan2(cross(vel_ne, ab), vel_ne.dot(ab));
    const float sin_eta1 =
        fast_clamp(xtrack_left / fast_max(l1_distance_m_, 0.1F), -kSinEta1Max, kSinEta1Max);
    const float eta1 = fast_asin(sin_eta1);
    eta = eta1 + eta2;
    nav_bearing_rad_ = wrap_pi(fast_atan2(ab.y(), ab.x()) + eta1);
  }
  eta = fast_clamp(eta, -kPi / 2.0F, kPi / 2.0F);
  lateral_accel_ = k_l1_ * gs * gs / l1_distance_m_ * sin_cos(eta).sin;
  bearing_error_rad_ = eta;
  circle_mode_ = false;
  roll_setpoint_step(dt_s);
}

void L1Controller::navigate_loiter(const Eigen::Vector2f& center_ne, const Eigen::Vector2f& pos_ne,
                                   float radius_m, int direction, const Eigen::Vector2f& vel_ne,
                                   float dt_s) {
  const float dir = direction < 0 ? -1.0F : 1.0F;
  const float omega = 2.0F * kPi / config_.period_s;
  const float k_crosstrack = omega * omega;
  const float k_velocity = 2.0F * config_.damping * omega;

  const float gs = fast_max(vel_ne.norm(), kGroundSpeedMin);
  l1_distance_m_ = l1_ratio_ * gs;

  Eigen::Vector2f c_to_p = pos_ne - center_ne;
  const float dist_c = c_to_p.norm();
  // Exactly over the centre the radial direction is undefined: pick north.
  const Eigen::Vector2f c_to_p_unit =
      dist_c > 1.0e-4F ? Eigen::Vector2f(c_to_p / dist_c) : Eigen::Vector2f(1.0F, 0.0F);

  // Capture law: L1 towards the centre (bearing error of the velocity to the centre).
  const float xtrack_vel_center = cross(c_to_p_unit, vel_ne);  // tangential speed, + clockwise
  const float ltrack_vel_center = -vel_ne.dot(c_to_p_unit);    // speed towards the centre
  const float eta =
      fast_clamp(fast_atan2(xtrack_vel_center, ltrack_vel_center), -kPi / 2.0F, kPi / 2.0F);
  const float accel_center = k_l1_ * gs * gs / l1_distance_m_ * sin_cos(eta).sin;

  // Circle law: PD on the radial error plus the centripetal term.
  const float xtrack_vel_circle = -ltrack_vel_center;  // outward speed
  const float xtrack_err_circle = dist_c - radius_m;   // + outside
  float accel_circle_pd = xtrack_err_circle * k_crosstrack + xtrack_vel_circle * k_velocity;
  const float tangent_vel = xtrack_vel_center * dir;
  // Flying the wrong way round: do not let the PD term turn the aircraft away from the circle.
  if (tangent_vel < 0.0F) accel_circle_pd = fast_max(accel_circle_pd, 0.0F);
  const float accel_centripetal =
      tangent_vel * tangent_vel / fast_max(0.5F * radius_m, radius_m + xtrack_err_circle);
  const float accel_circle = dir * (accel_circle_pd + accel_centripetal);

  crosstrack_error_m_ = xtrack_err_circle;
  nav_bearing_rad_ = fast_atan2(-c_to_p_unit.y(), -c_to_p_unit.x());
  // PX4: outside the circle, capture while the capture law turns less in the loiter direction
  // than the circle law (dir * a_capture < dir * a_circle); far out heading in, capture gives 0.
  if (xtrack_err_circle > 0.0F && dir * accel_center < dir * accel_circle) {
    lateral_accel_ = accel_center;
    circle_mode_ = false;
    bearing_error_rad_ = eta;
  } else {
    lateral_accel_ = accel_circle;
    circle_mode_ = true;
    bearing_error_rad_ = 0.0F;
  }
  update_roll_setpoint(dt_s);
}

void L1Controller::navigate_heading(float heading_sp_rad, float heading_rad,
                                    const Eigen::Vector2f& vel_ne, float dt_s) {
  const float eta_raw = wrap_pi(wrap_pi(heading_sp_rad) - wrap_pi(heading_rad));
  const float eta = fast_clamp(eta_raw, -kPi / 2.0F, kPi / 2.0F);
  const float gs = vel_ne.norm();
  // PX4 keeps the L1 distance current here too (gs / omega_h), so switch_distance() is not stale.
  l1_distance_m_ = gs / heading_omega_;
  lateral_accel_ = 2.0F * sin_cos(eta).sin * gs * heading_omega_;
  nav_bearing_rad_ = wrap_pi(heading_sp_rad);
  bearing_error_rad_ = eta_raw;  // PX4 reports the error before the +-90 deg clamp
  crosstrack_error_m_ = 0.0F;
  circle_mode_ = false;
  update_roll_setpoint(dt_s);
}

void L1Controller::navigate_level_flight(float heading_rad, float dt_s) {
  lateral_accel_ = 0.0F;
  nav_bearing_rad_ = wrap_pi(heading_rad);
  bearing_error_rad_ = 0.0F;
  crosstrack_error_m_ = 0.0F;
  circle_mode_ = false;
  update_roll_setpoint(dt_s);
}

void L1Controller::update_roll_setpoint(float dt_s) {
  roll_setpoint_step(dt_s);
}

void L1Controller::roll_setpoint_step(float dt_s) {
  float roll = fast_atan2(lateral_accel_ / kGravity, 1.0F);
  if (!std::isfinite(roll)) return;  // keep the last good setpoint
  roll = fast_clamp(roll, -config_.roll_limit_rad, config_.roll_limit_rad);
  if (dt_s > 0.0F && config_.roll_slew_max_rad_s > 0.0F) {
    const float step = config_.roll_slew_max_rad_s * dt_s;
    roll = fast_clamp(roll, roll_sp_rad_ - step, roll_sp_rad_ + step);
  }
  roll_sp_rad_ = roll;
}

}  // namespace fc
