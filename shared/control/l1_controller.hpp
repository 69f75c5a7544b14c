// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <algorithm>

namespace fc {

/// L1 lateral guidance settings, SI units (PX4 v1.10 defaults).
struct L1Config {
  float period_s = 20.0F;                  ///< FW_L1_PERIOD
  float damping = 0.75F;                   ///< FW_L1_DAMPING
  float roll_slew_max_rad_s = 1.5707964F;  ///< FW_L1_R_SLEW_MAX (90 deg/s); 0 = no slew limit
  float roll_limit_rad = 0.87266463F;      ///< FW_R_LIM (50 deg)
};

/// PX4 v1.10 (ECL) L1 lateral guidance: waypoint line tracking, loiter and heading hold, giving a
/// lateral acceleration and a roll setpoint. Horizontal frame: north/east metres, velocities m/s.
/// Sign convention (PX4's): positive lateral acceleration and roll turn the aircraft right.
class L1Controller {
 public:
  explicit L1Controller(const L1Config& config = {});

  /// Takes new settings; the state (last roll setpoint) is kept.
  void configure(const L1Config& config);

  /// Tracks the line A -> B. Positions NE m from home, vel_ne ground velocity NE m/s, dt s (slew).
  void navigate_waypoints(const Eigen::Vector2f& a_ne, const Eigen::Vector2f& b_ne,
                          const Eigen::Vector2f& pos_ne, const Eigen::Vector2f& vel_ne, float dt_s);

  /// Circles `center_ne` at `radius_m` (> 0); direction +1 clockwise seen from above, -1 counter.
  void navigate_loiter(const Eigen::Vector2f& center_ne, const Eigen::Vector2f& pos_ne,
                       float radius_m, int direction, const Eigen::Vector2f& vel_ne, float dt_s);

  /// Holds a ground track heading. Headings rad from north, clockwise.
  void navigate_heading(float heading_sp_rad, float heading_rad, const Eigen::Vector2f& vel_ne,
                        float dt_s);

  /// Wings level (zero lateral acceleration), still slew-limited.
  void navigate_level_flight(float heading_rad, float dt_s);

  /// Forgets the slew state: the next roll setpoint starts from `roll_rad`.
  void reset(float roll_rad = 0.0F);

  /// Distance at which a waypoint counts as reached by guidance: min(wp_radius, L1 distance), m.
  /// Inline: the navigator asks for it on every step.
  float switch_distance(float wp_radius_m) const { return std::min(wp_radius_m, l1_distance_m_); }

  float roll_setpoint() const { return roll_sp_rad_; }    ///< rad, clamped and slewed
  float lateral_accel() const { return lateral_accel_; }  ///< m/s^2, positive right
  float nav_bearing() const { return nav_bearing_rad_; }  ///< rad from north (yaw setpoint)
  /// eta, rad (heading mode: the wrapped heading error before the +-90 deg clamp, as PX4)
  float bearing_error() const { return bearing_error_rad_; }
  /// Cross-track error, m; PX4's sign: positive when the aircraft is right of A -> B.
  float crosstrack_error() const { return crosstrack_error_m_; }
  float l1_distance() const { return l1_distance_m_; }  ///< m (heading mode: Vg / omega_h)
  bool circle_mode() const { return circle_mode_; }     ///< loitering on the circle (not capturing)

  const L1Config& config() const { return config_; }

 private:
  /// The roll setpoint from lateral_accel_: inline in navigate_waypoints (the 50 Hz path: no
  /// call), out of line for the other modes (one copy of the code for them).
  [[gnu::always_inline]] inline void roll_setpoint_step(float dt_s);
  void update_roll_setpoint(float dt_s);

  L1Config config_;
  float l1_ratio_ = 0.0F;       ///< L1 distance per ground speed, s
  float k_l1_ = 0.0F;           ///< 4 zeta^2
  float heading_omega_ = 0.0F;  ///< rad/s
  float roll_sp_rad_ = 0.0F;
  float lateral_accel_ = 0.0F;
  float nav_bearing_rad_ = 0.0F;
  float bearing_error_rad_ = 0.0F;
  float crosstrack_error_m_ = 0.0F;
  float l1_distance_m_ = 20.0F;
  bool circle_mode_ = false;
};

}  // namespace fc
