// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>

#include "shared/control/euler.hpp"
#include "shared/control/l1_controller.hpp"
#include "shared/control/landing_slope.hpp"
#include "shared/control/launch_detector.hpp"
#include "shared/control/mission_controller.hpp"
#include "shared/control/tecs.hpp"
#include "shared/core/mission_item.hpp"
#include "shared/core/vehicle_state.hpp"

namespace fc {

/// Everything the position controller needs, SI units (PX4 v1.10 defaults).
/// Built from a ParamStore by load_position_config() (position_params.hpp).
struct PositionControllerConfig {
  L1Config l1;
  TecsConfig tecs;
  LaunchConfig launch;
  MissionConfig mission;
  float ground_speed_min_m_s = 5.0F;   ///< FW_GND_SPD_MIN
  float airspeed_min_m_s = 10.0F;      ///< FW_AIRSPD_MIN
  float airspeed_trim_m_s = 15.0F;     ///< FW_AIRSPD_TRIM (cruise setpoint)
  float airspeed_max_m_s = 20.0F;      ///< FW_AIRSPD_MAX
  float throttle_min = 0.0F;           ///< FW_THR_MIN
  float throttle_max = 1.0F;           ///< FW_THR_MAX
  float throttle_cruise = 0.6F;        ///< FW_THR_CRUISE
  float throttle_idle = 0.15F;         ///< FW_THR_IDLE (before the motor is enabled)
  float pitch_min_rad = -0.78539816F;  ///< FW_P_LIM_MIN (-45 deg)
  float pitch_max_rad = 0.78539816F;   ///< FW_P_LIM_MAX (45 deg)
  float climbout_diff_m = 10.0F;  ///< FW_CLMBOUT_DIFF: climbout while further below take-off height
  float takeoff_pitch_min_rad = 0.17453292F;  ///< FW_TKO_PITCH_MIN (10 deg, fixed in v1.10)
  float takeoff_nav_alt_m = 5.0F;  ///< RWTO_NAV_ALT: wings level below this height after launch
  float takeoff_roll_limit_rad = 0.26179939F;  ///< 15 deg while in climbout (PX4 fixed value)
};

/// The attitude setpoint for the attitude controller (PX4's vehicle_attitude_setpoint).
struct PositionControlOutput {
  float roll_sp_rad = 0.0F;      ///< rad, positive right wing down
  float pitch_sp_rad = 0.0F;     ///< rad, positive nose up
  float yaw_sp_rad = 0.0F;       ///< rad from north (used only by a wheel controller)
  float throttle_sp = 0.0F;      ///< [0, 1]
  bool reset_integrals = false;  ///< waiting for launch: attitude integrators must stay at zero
  bool reset_roll_integral =
      false;  ///< PX4: just left the loiter circle, reset the roll integrator
};

/// Position-control internals for logging.
struct PositionControlStatus {
  MissionPhase phase = MissionPhase::Takeoff;
  LaunchState launch = LaunchState::Waiting;
  std::size_t mission_index = 0;
  bool mission_finished = false;
  SetpointType setpoint_type = SetpointType::Position;
  float wp_north_m = 0.0F;  ///< current setpoint, m from home
  float wp_east_m = 0.0F;
  float alt_sp_m = 0.0F;             ///< altitude demand given to TECS, m above home
  float airspeed_sp_m_s = 0.0F;      ///< airspeed demand given to TECS (EAS)
  float acceptance_radius_m = 0.0F;  ///< navigator horizontal acceptance radius
  float distance_to_wp_m = 0.0F;     ///< horizontal
  float l1_switch_distance_m = 0.0F;
  float crosstrack_error_m = 0.0F;  ///< PX4 sign: positive right of track
  float lateral_accel_m_s2 = 0.0F;  ///< L1 demand, positive right
  float bearing_error_rad = 0.0F;
  float nav_bearing_rad = 0.0F;
  float l1_distance_m = 0.0F;
  bool circle_mode = false;
  bool climbout = false;
  bool land_on_slope = false;      ///< landing: the glide slope was captured
  bool land_flaring = false;       ///< landing: the flare started (no return)
  bool land_heading_hold = false;  ///< landing: heading hold on the approach bearing (no return)
  bool land_throttle_limited = false;       ///< landing: below FW_LND_TLALT, FW_THR_LND_MAX applies
  float groundspeed_undershoot_m_s = 0.0F;  ///< added to the airspeed demand (head wind)
  TecsStatus tecs;
  std::uint32_t invalid_input_count = 0;  ///< updates skipped for non-finite state or dt
};

/// PX4 v1.10 fw_pos_control_l1 in auto (mission) mode, run at 50 Hz: the navigator
/// (MissionController) gives the line A -> B, L1 gives roll, TECS gives pitch and throttle,
/// launch detection gates the take-off. Frames: NED from home; altitude = -pos_ned.z.
class PositionController {
 public:
  explicit PositionController(const PositionControllerConfig& config = {});

  /// New settings (e.g. after a parameter change); states are kept.
  void configure(const PositionControllerConfig& config);

  /// Validates and starts a mission; see MissionController::load. The span must outlive *this.
  /// Loaded in flight, the launch is not repeated (the take-off item is then a climb, if needed).
  MissionCheck load_mission(std::span<const MissionItem> items);

  /// Abandons the mission and returns to launch.
  void command_rtl(const VehicleState& state);
  /// Loiters where the aircraft is (MissionController::command_hold); resume_mission() ends it.
  void command_hold(const VehicleState& state);
  /// Loiters about a given point and height, NAV_LOITER_RAD (a failsafe's auto-recovery);
  /// resume_mission() ends it.
  void command_hold_at(const Eigen::Vector2f& ne_m, float alt_m);
  /// Lands straight ahead (MissionController::command_land); resume_mission() ends it.
  void command_land(const VehicleState& state);
  void resume_mission(const VehicleState& state);

  /// One step. dt_s is the time since the previous call (0.02 s at 50 Hz).
  /// A non-finite state or dt <= 0 holds the previous output and is counted.
  const PositionControlOutput& update(const VehicleState& state, float dt_s);
  /// The same with the state's attitude already converted (the application does it once a tick).
  const PositionControlOutput& update(const VehicleState& state, const AttitudeSolution& att,
                                      float dt_s);
  /// The same for a caller that has already checked every element of `state` finite (the flight
  /// application checks each tick's state before any controller sees it): the check is not done
  /// twice. dt_s is still checked.
  const PositionControlOutput& update_checked(const VehicleState& state,
                                              const AttitudeSolution& att, float dt_s);

  /// update_checked() in two parts, for a caller that spreads one 50 Hz update over two base
  /// ticks (the flight application does: no tick carries all of it). update_lateral() is the
  /// navigator, L1 and everything that decides TECS's demand but its airspeed (roll, yaw, the
  /// height and limits, the landing's decisions); update_longitudinal() then completes the
  /// demand's airspeed (the ground-speed undershoot, the turn's stall floor) and runs TECS, both on
  /// its own tick's state, with the dt of update_lateral() (pitch, throttle). update_checked() is
  /// the two on one state.
  /// Without a pending demand (not launched, a rejected dt) update_longitudinal() does nothing.
  const PositionControlOutput& update_lateral(const VehicleState& state,
                                              const AttitudeSolution& att, float dt_s);
  const PositionControlOutput& update_longitudinal(const VehicleState& state,
                                                   const AttitudeSolution& att);
  /// update_lateral() in two parts, for a caller that runs the navigator as its own task (PX4
  /// v1.10: the navigator module publishes the position setpoint triplet, fw_pos_control_l1 flies
  /// the one it last received). update_navigator() is the mission step alone (acceptance,
  /// advance; only once launched), on its own dt_s (the time since its previous call; a dt_s <= 0
  /// or non-finite skips the step); update_l1() is update_lateral() on the setpoint pair the last
  /// update_navigator() (or command) left, without a mission step.
  void update_navigator(const VehicleState& state, float dt_s);
  const PositionControlOutput& update_l1(const VehicleState& state, const AttitudeSolution& att,
                                         float dt_s);

  const PositionControlOutput& output() const { return out_; }
  /// L1 / TECS / mission internals as of the last update (built on request).
  PositionControlStatus status() const;
  std::size_t mission_index() const { return mission_.current_index(); }
  bool mission_finished() const { return mission_.finished(); }
  /// L1's switch distance now, m: with 1.2 NAV_LOITER_RAD the navigator's loiter acceptance.
  float l1_switch_distance() const;
  const PositionControllerConfig& config() const { return config_; }

 private:
  /// Whether lateral() takes the navigator's step first (update_lateral) or flies the setpoint
  /// pair the navigator last left (update_l1).
  enum class Navigator : std::uint8_t { InUpdate, Apart };
  const PositionControlOutput& lateral(const VehicleState& state, const AttitudeSolution& att,
                                       float dt_s, Navigator navigator);
  /// Airspeed demand + ground-speed undershoot, floored at FW_AIRSPD_MIN / sqrt(cos(roll)) (the
  /// raised floor only with a valid airspeed, as PX4).
  /// Inline (as the other steps called from one place on the 50 Hz path: update_longitudinal's,
  /// lateral's): no call and argument set-up (firmware/budget/README.md, thirteenth round).
  [[gnu::always_inline]] inline float target_airspeed(float demand_m_s, float roll_sp_rad,
                                                      bool airspeed_valid) const;
  /// On TECS's tick (update_longitudinal), for the demand L1's part left.
  [[gnu::always_inline]] inline void update_groundspeed_undershoot(const VehicleState& s,
                                                                   const Eigen::Matrix3f& r_nb);
  /// Velocity L1 navigates on: ground velocity, or PX4's airspeed-along-heading vector when the
  /// ground speed is under 3 m/s or more than 90 deg off the heading (wind above airspeed).
  /// Out of line for the take-off and the landing; inline (nav_velocity_step) in control_position,
  /// the 50 Hz path of most updates.
  Eigen::Vector2f nav_velocity(const VehicleState& s, const Eigen::Matrix3f& r_nb) const;
  [[gnu::always_inline]] inline Eigen::Vector2f nav_velocity_step(
      const VehicleState& s, const Eigen::Matrix3f& r_nb) const;
  /// Leaves TECS's demand for update_longitudinal() (and its height for the log): the height, the
  /// airspeed asked, m/s EAS (with raise_airspeed update_longitudinal() adds the ground-speed
  /// undershoot and raises it to the bank's stall floor, target_airspeed), and the configured
  /// limits (written only when a caller changed them since: changed_tecs_limits()). curr is the
  /// setpoint L1 flew.
  void queue_tecs(float alt_sp_m, float airspeed_m_s, bool raise_airspeed,
                  const PositionSetpoint& curr, float dt_s);
  /// The queued demand, for a caller that changes its limits (take-off, flare): the next
  /// queue_tecs() restores the configured ones.
  TecsDemand& changed_tecs_limits() {
    tecs_pending_.limits_changed = true;
    return tecs_pending_.demand;
  }
  void control_takeoff(const VehicleState& s, const Eigen::Matrix3f& r_nb, float yaw_rad,
                       const PositionSetpoint& prev, const PositionSetpoint& curr, float dt_s);
  [[gnu::always_inline]] inline void control_position(const VehicleState& s,
                                                      const Eigen::Matrix3f& r_nb,
                                                      const PositionSetpoint& prev,
                                                      const PositionSetpoint& curr, float dt_s);
  /// PX4 v1.10 control_landing: the approach on the landing slope, the flare, the throttle limit.
  void control_landing(const VehicleState& s, const Eigen::Matrix3f& r_nb, float yaw_rad,
                       const PositionSetpoint& prev, const PositionSetpoint& curr, float dt_s);

  /// One landing's latched decisions (PX4's _land_* flags), cleared when a landing starts (each
  /// one the navigator starts: MissionController::land_sequence()).
  struct LandingState {
    bool active = false;
    std::uint32_t sequence = 0;        ///< the navigator's landing this state belongs to
    bool noreturn_horizontal = false;  ///< heading hold engaged
    bool noreturn_vertical = false;    ///< flare engaged
    bool on_slope = false;
    bool motor_limited = false;
    bool stay_on_ground = false;
    float flare_pitch_sp_rad = 0.0F;
    float flare_height_m = 0.0F;  ///< height above the landing point where the flare began
    float flare_curve_alt_last_m = 0.0F;
    float target_bearing_rad = 0.0F;
  };

  /// TECS's step as update_lateral() decided it, for update_longitudinal().
  struct PendingTecs {
    bool active = false;
    TecsDemand demand;
    float dt_s = 0.0F;
    /// The demand's airspeed is raised on TECS's tick (undershoot, stall floor); the climbout
    /// flies FW_AIRSPD_TRIM as asked.
    bool raise_airspeed = false;
    bool undershoot = false;      ///< a valid setpoint and L1 not circling: the undershoot applies
    bool pitch_override = false;  ///< the landing flare sends its own pitch, not TECS's
    float pitch_sp_rad = 0.0F;
    bool throttle_override = false;  ///< take-off: idle until the motor is enabled
    float throttle_sp = 0.0F;
    /// The demand's limits (airspeed, pitch, throttle, climbout) differ from the configured ones
    /// (changed_tecs_limits(), or a new configuration): queue_tecs() writes them again. Most
    /// updates (cruise, approach) fly the configured limits, which then stay in place.
    bool limits_changed = true;
  };

  PositionControllerConfig config_;
  PendingTecs tecs_pending_;
  L1Controller l1_;
  Tecs tecs_;
  LaunchDetector launch_;
  MissionController mission_;
  LandingSlope landing_slope_;
  LandingState landing_;
  PositionControlOutput out_;
  Eigen::Vector2f last_pos_ne_ = Eigen::Vector2f::Zero();  ///< position at the last update, m
  PositionControlStatus status_;
  Eigen::Vector2f launch_ne_ = Eigen::Vector2f::Zero();  ///< where the launch was detected
  float launch_heading_rad_ = 0.0F;
  float groundspeed_undershoot_ = 0.0F;  ///< m/s
  /// m/s EAS: at or above it target_airspeed's stall floor cannot bind (set in configure()).
  float airspeed_floor_bound_m_s_ = 0.0F;
};

}  // namespace fc
