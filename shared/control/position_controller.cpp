// SPDX-License-Identifier: MIT
#include "shared/control/position_controller.hpp"

#include <cmath>
#include <limits>

#include "shared/control/euler.hpp"
#include "shared/core/fast_min_max.hpp"
#include "shared/core/sin_cos.hpp"

namespace fc {
namespace {

constexpr float kSwitchDistanceMax = 500.0F;  ///< m, PX4 asks L1 for switch_distance(500)
constexpr float kNavGroundSpeedMin = 3.0F;    ///< m/s: below it L1 navigates on the airspeed

bool airspeed_usable(const VehicleState& s) {
  return s.airspeed_valid && std::isfinite(s.airspeed_ias) && s.airspeed_ias > 0.0F;
}

/// Every element finite, with one comparison: x - x is exactly 0 for a finite x and NaN for NaN or
/// +-Inf, so the sum of those is 0 exactly when all are finite.
bool finite_state(const VehicleState& s) {
  const auto z = [](float x) { return x - x; };
  const Eigen::Vector4f& q = s.q_nb.coeffs();
  const float sum = z(q.x()) + z(q.y()) + z(q.z()) + z(q.w()) + z(s.pos_ned.x()) +
                    z(s.pos_ned.y()) + z(s.pos_ned.z()) + z(s.vel_ned.x()) + z(s.vel_ned.y()) +
                    z(s.vel_ned.z()) + z(s.accel_b.x()) + z(s.accel_b.y()) + z(s.accel_b.z());
  return sum == 0.0F;
}

}  // namespace

PositionController::PositionController(const PositionControllerConfig& config) {
  configure(config);
}

void PositionController::configure(const PositionControllerConfig& config) {
  config_ = config;
  l1_.configure(config_.l1);
  tecs_.configure(config_.tecs);
  launch_.configure(config_.launch);
  mission_.configure(config_.mission);
  landing_slope_ = config_.mission.landing.slope();
  tecs_pending_.limits_changed = true;  // the next demand takes the new limits
  // The highest stall floor target_airspeed can raise to while |roll| <= FW_R_LIM: 1/sqrt of
  // cos(FW_R_LIM), less 1e-5 for sin_cos's error (3e-7) and raised by 1e-4 for the division's
  // and square root's rounding. At or above it the floor cannot bind (target_airspeed skips it);
  // with a roll limit near 90 deg there is no such bound.
  const float c_limit = std::cos(config_.l1.roll_limit_rad);
  airspeed_floor_bound_m_s_ =
      c_limit > 0.01F ? 1.0001F * config_.airspeed_min_m_s / std::sqrt(c_limit - 1.0e-5F)
                      : std::numeric_limits<float>::infinity();
}

MissionCheck PositionController::load_mission(std::span<const MissionItem> items) {
  // The launch state is kept: a mission loaded in flight must not put the aircraft back on the
  // rail. Its take-off item is then accepted at once unless the aircraft is well below it.
  return mission_.load(items);
}

void PositionController::command_rtl(const VehicleState& state) {
  if (!finite_state(state)) return;
  mission_.command_rtl(state.pos_ned.head<2>(), -state.pos_ned.z());
}

void PositionController::command_hold(const VehicleState& state) {
  if (!finite_state(state)) return;
  mission_.command_hold(state.pos_ned.head<2>(), -state.pos_ned.z());
}

void PositionController::command_hold_at(const Eigen::Vector2f& ne_m, float alt_m) {
  if (!ne_m.allFinite() || !std::isfinite(alt_m)) return;
  mission_.command_hold(ne_m, alt_m);
}

float PositionController::l1_switch_distance() const {
  return l1_.switch_distance(kSwitchDistanceMax);
}

void PositionController::command_land(const VehicleState& state) {
  if (!finite_state(state)) return;
  mission_.command_land(state.pos_ned.head<2>());
}

void PositionController::resume_mission(const VehicleState& state) {
  if (!finite_state(state)) return;
  mission_.resume_mission(state.pos_ned.head<2>(), -state.pos_ned.z());
}

float PositionController::target_airspeed(float demand_m_s, float roll_sp_rad,
                                          bool airspeed_valid) const {
  // Stall speed grows with sqrt(load factor) = 1/sqrt(cos(roll)): raise the floor in turns.
  const float v = demand_m_s + groundspeed_undershoot_;
  // Above the highest floor the roll limit allows, the floor changes nothing: clamp(v, floor, max)
  // is then min(v, max), the same bits, without the cosine (a NaN v takes the whole path).
  if (v >= airspeed_floor_bound_m_s_ && std::fabs(roll_sp_rad) <= config_.l1.roll_limit_rad)
    return fast_min(v, config_.airspeed_max_m_s);
  float v_min = config_.airspeed_min_m_s;
  const float c = sin_cos(roll_sp_rad).cos;
  if (airspeed_valid && c > 0.0F)
    v_min = fast_clamp(v_min / std::sqrt(c), config_.airspeed_min_m_s, config_.airspeed_max_m_s);
  return fast_clamp(v, v_min, config_.airspeed_max_m_s);
}

Eigen::Vector2f PositionController::nav_velocity(const VehicleState& s,
                                                 const Eigen::Matrix3f& r_nb) const {
  return nav_velocity_step(s, r_nb);
}

Eigen::Vector2f PositionController::nav_velocity_step(const VehicleState& s,
                                                      const Eigen::Matrix3f& r_nb) const {
  const Eigen::Vector2f gs = s.vel_ned.head<2>();
  if (!airspeed_usable(s)) return gs;
  // (cos yaw, sin yaw) is the nose's horizontal direction: no atan2 / sin / cos needed.
  const Eigen::Vector2f nose(r_nb(0, 0), r_nb(1, 0));
  const float n = nose.norm();
  if (n < 1.0e-3F) return gs;  // nose vertical: heading undefined
  const Eigen::Vector2f air = nose * (s.airspeed_ias / n);
  // angle(air, gs) > 90 deg  <=>  air . gs < 0
  if (air.dot(gs) < 0.0F || gs.norm() < kNavGroundSpeedMin) return air;
  return gs;
}

void PositionController::update_groundspeed_undershoot(const VehicleState& s,
                                                       const Eigen::Matrix3f& r_nb) {
  if (!tecs_pending_.undershoot) {
    groundspeed_undershoot_ = 0.0F;
    return;
  }
  // v1.10: the ground speed along the nose must reach FW_GND_SPD_MIN (strong head wind: fly
  // faster so the aircraft still makes progress).
  Eigen::Vector2f nose(r_nb(0, 0), r_nb(1, 0));
  const float n = nose.norm();
  if (n < 1.0e-3F) {
    groundspeed_undershoot_ = 0.0F;
    return;
  }
  nose /= n;
  const float gs_along_nose = nose.dot(s.vel_ned.head<2>());
  groundspeed_undershoot_ = fast_max(config_.ground_speed_min_m_s - gs_along_nose, 0.0F);
}

void PositionController::queue_tecs(float alt_sp_m, float airspeed_m_s, bool raise_airspeed,
                                    const PositionSetpoint& curr, float dt_s) {
  tecs_pending_.active = true;
  // Written in place (no demand built and copied); the configured limits only when a caller
  // changed them (changed_tecs_limits()) or the configuration is new: the same demand each time.
  TecsDemand& d = tecs_pending_.demand;
  d.altitude_sp_m = alt_sp_m;
  d.airspeed_sp_m_s = airspeed_m_s;
  if (tecs_pending_.limits_changed) {
    d.airspeed_min_m_s = config_.airspeed_min_m_s;
    d.airspeed_max_m_s = config_.airspeed_max_m_s;
    d.pitch_min_rad = config_.pitch_min_rad;
    d.pitch_max_rad = config_.pitch_max_rad;
    d.throttle_min = config_.throttle_min;
    d.throttle_max = config_.throttle_max;
    d.throttle_cruise = config_.throttle_cruise;
    d.climbout = false;
    d.pitch_min_climbout_rad = config_.pitch_min_rad;
    tecs_pending_.limits_changed = false;
  }
  tecs_pending_.dt_s = dt_s;
  tecs_pending_.raise_airspeed = raise_airspeed;
  // L1 has navigated this update: whether it circles is decided (it does not run again before
  // TECS), and the setpoint is the one it flew (a command on TECS's tick does not change it).
  tecs_pending_.undershoot = curr.valid && !l1_.circle_mode();
  tecs_pending_.pitch_override = false;
  tecs_pending_.throttle_override = false;
  status_.alt_sp_m = alt_sp_m;
}

const PositionControlOutput& PositionController::update_longitudinal(const VehicleState& s,
                                                                     const AttitudeSolution& att) {
  if (!tecs_pending_.active) return out_;
  tecs_pending_.active = false;
  TecsInput in;
  in.altitude_m = -s.pos_ned.z();
  in.climb_rate_m_s = -s.vel_ned.z();
  in.airspeed_valid = airspeed_usable(s);
  in.airspeed_eas_m_s = s.airspeed_ias;
  in.eas_to_tas = in.airspeed_valid && std::isfinite(s.airspeed_tas) && s.airspeed_ias > 1.0F
                      ? s.airspeed_tas / s.airspeed_ias
                      : 1.0F;
  in.accel_x_m_s2 = s.accel_b.x();
  in.r_nb = att.r_nb;
  in.pitch_rad = att.pitch_rad;
  in.in_air = launch_.launched();
  // The rest of the demand, on this tick (moved from L1's to even the two ticks' costs): the
  // ground-speed undershoot from this state and the stall floor of the roll L1 set. PX4 v1.10
  // computes them in the same position update as L1; here they are one tick (4 ms) later, on the
  // state TECS flies on, within the lag PX4's own asynchronous topics have. update() (both parts
  // on one state) is unchanged to the bit.
  update_groundspeed_undershoot(s, att.r_nb);
  TecsDemand& d = tecs_pending_.demand;
  if (tecs_pending_.raise_airspeed)
    d.airspeed_sp_m_s = target_airspeed(d.airspeed_sp_m_s, out_.roll_sp_rad, in.airspeed_valid);
  status_.airspeed_sp_m_s = d.airspeed_sp_m_s;
  status_.climbout = d.climbout;
  const TecsOutput t = tecs_.update(in, d, tecs_pending_.dt_s);
  out_.pitch_sp_rad = tecs_pending_.pitch_override ? tecs_pending_.pitch_sp_rad : t.pitch_sp_rad;
  out_.throttle_sp = tecs_pending_.throttle_override ? tecs_pending_.throttle_sp : t.throttle_sp;
  return out_;
}

void PositionController::control_takeoff(const VehicleState& s, const Eigen::Matrix3f& r_nb,
                                         float yaw_rad, const PositionSetpoint& prev,
                                         const PositionSetpoint& curr, float dt_s) {
  // PX4 v1.10: at least max(the NAV_TAKEOFF item's param 1, 10 deg) on the rail and in climbout.
  const float takeoff_pitch_min =
      fast_max(config_.takeoff_pitch_min_rad, mission_.takeoff_pitch_min());
  if (!launch_.launched()) {
    // On the rail / in the hand: wings level, nose up, idle, integrators held at zero.
    launch_ne_ = s.pos_ned.head<2>();
    launch_heading_rad_ = yaw_rad;
    l1_.reset(0.0F);
    tecs_.reset();
    out_.roll_sp_rad = 0.0F;
    out_.pitch_sp_rad = takeoff_pitch_min;
    out_.yaw_sp_rad = yaw_rad;
    out_.throttle_sp = config_.throttle_idle;
    out_.reset_integrals = true;
    status_.alt_sp_m = curr.alt_m;
    status_.climbout = false;
    return;
  }
  out_.reset_integrals = false;

  const Eigen::Vector2f pos = s.pos_ned.head<2>();
  const Eigen::Vector2f vel = nav_velocity(s, r_nb);
  const float alt = -s.pos_ned.z();
  if (alt < config_.takeoff_nav_alt_m) {
    l1_.navigate_level_flight(launch_heading_rad_, dt_s);  // too low to bank
  } else if ((curr.ne - prev.ne).norm() < 1.0F) {
    l1_.navigate_heading(launch_heading_rad_, yaw_rad, vel,
                         dt_s);  // take-off over home: keep the launch heading
  } else {
    l1_.navigate_waypoints(prev.ne, curr.ne, pos, vel, dt_s);
  }
  out_.roll_sp_rad = l1_.roll_setpoint();
  out_.yaw_sp_rad = l1_.nav_bearing();

  const bool motor_on = launch_.state() == LaunchState::MotorsEnabled;
  const float takeoff_throttle = motor_on ? config_.throttle_max : config_.throttle_idle;
  const float pitch_max = launch_.pitch_max(config_.pitch_max_rad);
  const float alt_error = curr.alt_m - alt;

  if (config_.climbout_diff_m > 0.0F && alt_error > config_.climbout_diff_m) {
    // Climbout: full throttle, at least the take-off pitch, little bank to keep the lift. As PX4,
    // the limits passed are FW_P_LIM_MIN and the launch detector's maximum; TECS raises the
    // minimum to the climbout pitch from its second step.
    queue_tecs(curr.alt_m, config_.airspeed_trim_m_s, false, curr, dt_s);
    TecsDemand& d = changed_tecs_limits();
    d.pitch_max_rad = pitch_max;
    d.throttle_max = takeoff_throttle;
    d.climbout = true;
    d.pitch_min_climbout_rad = takeoff_pitch_min;
    out_.roll_sp_rad = fast_clamp(out_.roll_sp_rad, -config_.takeoff_roll_limit_rad,
                                  config_.takeoff_roll_limit_rad);
  } else {
    // Outside climbout PX4 passes FW_P_LIM_MIN / FW_P_LIM_MAX (not the launch detector's limit).
    queue_tecs(curr.alt_m, config_.airspeed_trim_m_s, true, curr, dt_s);
    changed_tecs_limits().throttle_max = takeoff_throttle;
  }
  // Belt and braces, as PX4: idle until the motor is enabled, whatever TECS computed.
  if (!motor_on) {
    tecs_pending_.throttle_override = true;
    tecs_pending_.throttle_sp = config_.throttle_idle;
  }
}

void PositionController::control_position(const VehicleState& s, const Eigen::Matrix3f& r_nb,
                                          const PositionSetpoint& prev,
                                          const PositionSetpoint& curr, float dt_s) {
  out_.reset_integrals = false;
  const Eigen::Vector2f pos = s.pos_ned.head<2>();
  const Eigen::Vector2f vel = nav_velocity_step(s, r_nb);
  if (curr.type == SetpointType::Loiter) {
    l1_.navigate_loiter(curr.ne, pos, curr.loiter_radius_m, curr.loiter_direction, vel, dt_s);
  } else {
    l1_.navigate_waypoints(prev.valid ? prev.ne : curr.ne, curr.ne, pos, vel, dt_s);
  }
  out_.roll_sp_rad = l1_.roll_setpoint();
  out_.yaw_sp_rad = l1_.nav_bearing();
  // A mission's DO_CHANGE_SPEED replaces FW_AIRSPD_TRIM (PX4: the setpoint's cruising speed).
  const float cruise =
      mission_.cruise_airspeed() > 0.0F ? mission_.cruise_airspeed() : config_.airspeed_trim_m_s;
  queue_tecs(curr.alt_m, cruise, true, curr, dt_s);
}

void PositionController::control_landing(const VehicleState& s, const Eigen::Matrix3f& r_nb,
                                         float yaw_rad, const PositionSetpoint& prev,
                                         const PositionSetpoint& curr, float dt_s) {
  out_.reset_integrals = false;
  const LandingConfig& lc = config_.mission.landing;
  if (!landing_.active || landing_.sequence != mission_.land_sequence()) {
    // A new landing (also a Land after a Land, or a mission landing resumed after a failsafe's):
    // nothing of the previous one's heading hold, slope capture or flare carries over.
    landing_ = LandingState{};
    landing_.active = true;
    landing_.sequence = mission_.land_sequence();
  }
  const Eigen::Vector2f pos = s.pos_ned.head<2>();
  const Eigen::Vector2f vel = nav_velocity(s, r_nb);
  const float alt = -s.pos_ned.z();

  // The approach line: from the previous item to the landing point.
  const Eigen::Vector2f prev_ne = prev.valid ? prev.ne : curr.ne;
  Eigen::Vector2f approach = curr.ne - prev_ne;
  const float approach_len = approach.norm();
  approach = approach_len > 1.0e-3F ? Eigen::Vector2f(approach / approach_len)
                                    : Eigen::Vector2f(r_nb(0, 0), r_nb(1, 0)).normalized();
  const Eigen::Vector2f to_wp = curr.ne - pos;
  const float wp_distance = to_wp.norm();
  // PX4's "save" distances: the landing point is behind once the bearing to it differs from the
  // approach bearing by 90 deg or more.
  const bool passed = to_wp.dot(approach) <= 0.0F;
  const float wp_distance_save = passed ? 0.0F : wp_distance;

  // Lateral: L1 on the approach line towards a point 1000 m past the landing point (so it is
  // never "reached"); close in or once flaring (v1.10: wp_distance < FW_LND_HHDIST ||
  // land_noreturn_vertical, the flare decided on the previous step), hold the approach bearing
  // with at most 10 deg of bank.
  if ((lc.heading_hold_distance_m > 0.0F && wp_distance < lc.heading_hold_distance_m) ||
      landing_.noreturn_vertical || landing_.noreturn_horizontal) {
    if (!landing_.noreturn_horizontal) {
      landing_.target_bearing_rad = std::atan2(approach.y(), approach.x());
      landing_.noreturn_horizontal = true;
    }
    l1_.navigate_heading(landing_.target_bearing_rad, yaw_rad, vel, dt_s);
    constexpr float kRollLimit = 0.17453292F;  // 10 deg: the wing tips stay off the ground
    out_.roll_sp_rad = fast_clamp(l1_.roll_setpoint(), -kRollLimit, kRollLimit);
  } else {
    l1_.navigate_waypoints(prev_ne, curr.ne + 1000.0F * approach, pos, vel, dt_s);
    out_.roll_sp_rad = l1_.roll_setpoint();
  }
  out_.yaw_sp_rad = l1_.nav_bearing();

  // Vertical. Over the flat simulated ground the terrain is the landing item's altitude.
  const float terrain = curr.alt_m;
  const float airspeed_land = lc.airspeed_scale * config_.airspeed_min_m_s;
  const float throttle_land =
      config_.throttle_min + (config_.throttle_max - config_.throttle_min) * 0.1F;

  if (alt < terrain + landing_slope_.flare_alt_m() || landing_.noreturn_vertical) {
    // Flare (no return): the height demand follows the flare curve and never rises again.
    float throttle_max = config_.throttle_max;
    if (landing_.motor_limited || (alt < terrain + landing_slope_.motor_limit_alt_m() &&
                                   wp_distance_save < landing_slope_.flare_length_m() + 5.0F)) {
      throttle_max = fast_min(throttle_max, lc.throttle_max);
      landing_.motor_limited = true;
    }
    float flare_alt = landing_slope_.flare_altitude_save(wp_distance, passed);
    if ((landing_.noreturn_vertical && flare_alt > landing_.flare_curve_alt_last_m) ||
        landing_.stay_on_ground) {
      flare_alt = landing_.flare_curve_alt_last_m;
      landing_.stay_on_ground = true;
    }
    queue_tecs(terrain + flare_alt, airspeed_land, true, curr, dt_s);
    TecsDemand& d = changed_tecs_limits();
    d.pitch_min_rad = lc.flare_pitch_min_rad;
    d.pitch_max_rad = lc.flare_pitch_max_rad;
    d.throttle_min = 0.0F;
    d.throttle_max = throttle_max;
    d.throttle_cruise = throttle_land;
    d.pitch_min_climbout_rad =
        landing_.motor_limited ? lc.flare_pitch_min_rad : config_.pitch_min_rad;
    const float height = alt - terrain;
    if (!landing_.noreturn_vertical) {
      landing_.flare_pitch_sp_rad = 0.0F;
      landing_.flare_height_m = height;
      landing_.noreturn_vertical = true;
    } else if (s.vel_ned.z() > 0.1F && landing_.flare_height_m > 0.0F) {
      // The pitch sent is not TECS's: it rises from 0 to FW_LND_FL_PMIN with the height lost
      // since the flare began, and is held while the aircraft does not sink.
      landing_.flare_pitch_sp_rad =
          lc.flare_pitch_min_rad *
          fast_clamp((landing_.flare_height_m - height) / landing_.flare_height_m, 0.0F, 1.0F);
    }
    tecs_pending_.pitch_override = true;  // the flare's pitch, not TECS's
    tecs_pending_.pitch_sp_rad = landing_.flare_pitch_sp_rad;
    landing_.flare_curve_alt_last_m = flare_alt;
  } else {
    // Approach: on the slope once above it (and from then on), else hold the previous item's
    // height until the slope is met.
    const float slope_alt = landing_slope_.slope_altitude_save(wp_distance, passed);
    float alt_desired = prev.valid ? prev.alt_m : alt;
    if (alt > terrain + slope_alt || landing_.on_slope) {
      alt_desired = terrain + slope_alt;
      landing_.on_slope = true;
    }
    queue_tecs(alt_desired, airspeed_land, true, curr, dt_s);
  }
}

const PositionControlOutput& PositionController::update(const VehicleState& state, float dt_s) {
  return update(state, attitude_solution(state.q_nb), dt_s);
}

const PositionControlOutput& PositionController::update(const VehicleState& state,
                                                        const AttitudeSolution& att, float dt_s) {
  if (!finite_state(state)) {
    ++status_.invalid_input_count;  // hold the last setpoint; the attitude loop keeps flying it
    return out_;
  }
  return update_checked(state, att, dt_s);
}

const PositionControlOutput& PositionController::update_checked(const VehicleState& state,
                                                                const AttitudeSolution& att,
                                                                float dt_s) {
  update_lateral(state, att, dt_s);
  return update_longitudinal(state, att);
}

const PositionControlOutput& PositionController::update_lateral(const VehicleState& state,
                                                                const AttitudeSolution& att,
                                                                float dt_s) {
  return lateral(state, att, dt_s, Navigator::InUpdate);
}

const PositionControlOutput& PositionController::update_l1(const VehicleState& state,
                                                           const AttitudeSolution& att,
                                                           float dt_s) {
  return lateral(state, att, dt_s, Navigator::Apart);
}

void PositionController::update_navigator(const VehicleState& state, float dt_s) {
  if (!(dt_s > 0.0F) || !std::isfinite(dt_s)) return;  // as the update's: a rejected dt waits
  // The navigator only runs once airborne: a low take-off height must not be "reached" on the rail.
  if (!launch_.launched()) return;
  mission_.update(state.pos_ned.head<2>(), -state.pos_ned.z(),
                  l1_.switch_distance(kSwitchDistanceMax), dt_s);
}

const PositionControlOutput& PositionController::lateral(const VehicleState& state,
                                                         const AttitudeSolution& att, float dt_s,
                                                         Navigator navigator) {
  tecs_pending_.active = false;  // a demand not flown by now is stale
  if (!(dt_s > 0.0F) || !std::isfinite(dt_s)) {
    ++status_.invalid_input_count;
    return out_;
  }
  const Eigen::Matrix3f& r_nb = att.r_nb;
  const Eigen::Vector2f pos = state.pos_ned.head<2>();
  const float alt = -state.pos_ned.z();

  if (mission_.phase() == MissionPhase::Takeoff && !launch_.launched()) {
    launch_.update(dt_s, state.accel_b.x());
  }
  // The navigator only runs once airborne: a low take-off height must not be "reached" on the rail.
  const SetpointPair& sp =
      navigator == Navigator::InUpdate && launch_.launched()
          ? mission_.update(pos, alt, l1_.switch_distance(kSwitchDistanceMax), dt_s)
          : mission_.setpoints();
  const bool was_circle_mode = l1_.circle_mode();
  if (sp.current.type != SetpointType::Land) landing_.active = false;
  if (sp.current.type == SetpointType::Takeoff) {
    control_takeoff(state, r_nb, att.yaw_rad(), sp.previous, sp.current, dt_s);
  } else if (sp.current.type == SetpointType::Land) {
    control_landing(state, r_nb, att.yaw_rad(), sp.previous, sp.current, dt_s);
  } else {
    control_position(state, r_nb, sp.previous, sp.current, dt_s);
  }
  // PX4: just kicked out of the loiter circle, reset the roll integrator.
  out_.reset_roll_integral = was_circle_mode && !l1_.circle_mode();

  last_pos_ne_ = pos;
  return out_;
}

PositionControlStatus PositionController::status() const {
  // Built on request from the parts' own state: the 50 Hz update does not pay for it.
  PositionControlStatus s = status_;
  const SetpointPair& sp = mission_.setpoints();
  s.phase = mission_.phase();
  s.launch = launch_.state();
  s.mission_index = mission_.current_index();
  s.mission_finished = mission_.finished();
  s.setpoint_type = sp.current.type;
  s.wp_north_m = sp.current.ne.x();
  s.wp_east_m = sp.current.ne.y();
  s.acceptance_radius_m = mission_.acceptance_radius();
  s.distance_to_wp_m = (last_pos_ne_ - sp.current.ne).norm();
  s.l1_switch_distance_m = l1_.switch_distance(kSwitchDistanceMax);
  s.crosstrack_error_m = l1_.crosstrack_error();
  s.lateral_accel_m_s2 = l1_.lateral_accel();
  s.bearing_error_rad = l1_.bearing_error();
  s.nav_bearing_rad = l1_.nav_bearing();
  s.l1_distance_m = l1_.l1_distance();
  s.circle_mode = l1_.circle_mode();
  s.groundspeed_undershoot_m_s = groundspeed_undershoot_;
  s.land_on_slope = landing_.active && landing_.on_slope;
  s.land_flaring = landing_.active && landing_.noreturn_vertical;
  s.land_heading_hold = landing_.active && landing_.noreturn_horizontal;
  s.land_throttle_limited = landing_.active && landing_.motor_limited;
  s.tecs = tecs_.status();
  return s;
}

}  // namespace fc
