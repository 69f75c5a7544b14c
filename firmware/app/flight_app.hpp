// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "firmware/app/app_config.hpp"
#include "firmware/app/flight_status.hpp"
#include "firmware/app/imu_selection.hpp"
#include "firmware/app/sensor_input.hpp"
#include "firmware/app/sensor_monitors.hpp"
#include "firmware/perf/perf_counter.hpp"
#include "firmware/perf/task_budget.hpp"
#include "hal/rc_input.hpp"
#include "shared/control/attitude_controller.hpp"
#include "shared/control/mixer.hpp"
#include "shared/control/position_controller.hpp"
#include "shared/core/actuator.hpp"
#include "shared/core/mission_item.hpp"
#include "shared/core/schedule.hpp"
#include "shared/core/vehicle_state.hpp"
#include "shared/estimation/ekf.hpp"
#include "shared/failsafe/failsafe.hpp"
#include "shared/failure/failure_system.hpp"
#include "shared/plan/geofence.hpp"
#include "shared/plan/geofence_monitor.hpp"
#include "shared/rcac/rcac_attitude_augmentation.hpp"

namespace fw {

/// The flight application: one task graph, the same on every board and in SITL.
///   [sensors -> estimator (fc::Ekf) ->] state -> position control (L1 + TECS + mission, 50 Hz) ->
///   attitude control (angle P -> rate PI + FF, each optionally augmented by RCAC, 250 Hz) -> mixer
///   -> failure injector -> outputs (with FW_AF_INJECT = 1 the injector acts on the control
///   channels just before the mixer).
/// The failsafe (fc::Failsafe, PX4 v1.10's link-loss rules) decides at 50 Hz what flies: the mode
/// (Mission by default; Stabilized flies the sticks) or its action (hold, return, land, the
/// auto-recovery of fc::AutoRecovery, safe outputs).
/// The caller owns I/O and time: it calls tick() once per base tick (fc::kBaseTickUs) with the
/// latest state (or the sensor samples, which the onboard estimator turns into the state) and RC
/// frame, and sends the returned commands to the outputs.
/// Statically allocatable: no heap, nothing torn down.
/// The failsafe decides on one tick in kFailsafeDivider (50 Hz), this phase: not the position
/// control's, which is the worst tick.
inline constexpr std::uint8_t kFailsafeDivider = 5;
inline constexpr std::uint8_t kFailsafePhase = 4;
static_assert(fc::period_ticks(fc::Stage::PositionControl) == kFailsafeDivider &&
                  fc::stage_def(fc::Stage::PositionControl).phase_ticks != kFailsafePhase,
              "the failsafe must not share the position control's tick");
/// One 50 Hz position-control update is spread over three base ticks of its period (no tick
/// carries all of it): the navigator on kNavigatorPhase (PositionController::update_navigator),
/// L1 and TECS's height demand and limits on PositionControl's phase (update_l1), the demand's
/// airspeed (undershoot, stall floor) and TECS on the next tick (update_longitudinal: L1's tick
/// was the worst; firmware/budget/README.md, eleventh round), each on its own tick's state.
/// Task::Position counts the three together, once per update; position_part() each.
inline constexpr std::uint8_t kPositionTecsPhase =
    static_cast<std::uint8_t>(fc::stage_def(fc::Stage::PositionControl).phase_ticks + 1U);
static_assert(kPositionTecsPhase < kFailsafeDivider && kPositionTecsPhase != kFailsafePhase,
              "TECS's tick is in the period and not the failsafe's");
/// The navigator (the mission step: acceptance and advance) is a task of its own on this phase of
/// the 20 ms period, as PX4 v1.10 runs its navigator as its own module: it publishes the position
/// setpoint triplet, and fw_pos_control_l1 flies the one it last received. L1 on the next
/// PositionControl phase flies the pair this step left (PositionController::update_l1). On the
/// first tick the navigator runs first, then both parts.
inline constexpr std::uint8_t kNavigatorPhase = 4;
static_assert(kNavigatorPhase < kFailsafeDivider &&
                  fc::stage_def(fc::Stage::PositionControl).phase_ticks != kNavigatorPhase &&
                  kPositionTecsPhase != kNavigatorPhase,
              "the navigator has neither L1's nor TECS's tick");
/// The parts of a position-control update (position_part()).
enum class PositionPart : std::uint8_t {
  Lateral = 0,       ///< L1 and TECS's demand, on the navigator's last setpoints
  Longitudinal = 1,  ///< TECS
  Navigator = 2,     ///< the mission step (kNavigatorPhase)
};
inline constexpr std::size_t kPositionPartCount = 3;

/// The geofence check (GeofenceMonitor: every 200 ms on its own clock) is offered on one tick in
/// kFailsafeDivider, this phase: neither the position control's nor the failsafe's, so that
/// neither worst tick carries it. A breach is then acted on by the failsafe's next decision, one
/// tick later, as before.
inline constexpr std::uint8_t kGeofencePhase = 3;
static_assert(kGeofencePhase < kFailsafeDivider && kGeofencePhase != kFailsafePhase &&
                  fc::stage_def(fc::Stage::PositionControl).phase_ticks != kGeofencePhase &&
                  kPositionTecsPhase != kGeofencePhase,
              "the geofence check has a tick of its own");

/// Why the constructor refused part of its configuration (status().config_fault says which).
struct ConfigCheck {
  fc::FailureTableCheck failure{};  ///< the failure table: the rules' or AppConfig::failure_table
  fc::FailureTableCheck failure_fallback{};  ///< the default rules, switched off, after a refusal
  fc::RcacConfigError rcac = fc::RcacConfigError::None;  ///< RCAC's configure()
  fc::RcacAxis rcac_axis = fc::RcacAxis::PitchAngle;     ///< the offending RCAC channel
  /// AppConfig::estimator refused: the estimator never aligns, so a sensor input never arms.
  fc::EkfConfigError estimator = fc::EkfConfigError::None;
  /// Unreachable failure states are flown (the user's choice): reported in `failure`, not refused.
  bool ok() const {
    return (failure.ok() || failure.error == fc::FailureTableError::Unreachable) &&
           rcac == fc::RcacConfigError::None && estimator == fc::EkfConfigError::None;
  }
};

class FlightApp {
 public:
  /// A configuration a module refuses is not dropped: status().config_fault and config_check()
  /// report it on every tick, and the refused module is left safe (see ConfigFault).
  explicit FlightApp(const AppConfig& config);
  FlightApp(const FlightApp&) = delete;
  FlightApp& operator=(const FlightApp&) = delete;

  /// Validates and starts a mission (the span must outlive the app). Nothing flies from a bad one.
  fc::MissionCheck load_mission(std::span<const fc::MissionItem> mission);
  /// Replaces the geofence (copied: the board keeps its own fence store). Checked from the next
  /// position-control tick; a breach is acted on as GF_ACTION says (AppConfig::geofence).
  void load_geofence(const fc::Geofence& fence) { fence_ = fence; }
  const fc::Geofence& geofence() const { return fence_; }

  /// One base tick on a state (HIL state mode, SITL on truth). Returns the actuator commands
  /// after the failure injector.
  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                            const hal::RcFrame& rc);
  /// One base tick on sensor samples: the onboard estimator runs first and the controllers fly
  /// its output. Until its preflight check has passed once (FlightStatus::estimator_check) the
  /// application is disarmed: safe outputs, no launch detection, no failsafe. Do not mix with the
  /// state tick in one flight.
  /// `sensors` is the drivers' buffer of this tick, attacked in place by the sensor injector
  /// (the joint chain, a sensor failed): afterwards it holds what the estimator, the voters and
  /// the checks saw, as a failed sensor's own output would (PX4: the injection sits between the
  /// drivers and the estimator). Give each tick a buffer of new samples, never an attacked one.
  fc::ActuatorCommands tick(std::uint64_t now_us, SensorInput& sensors, const hal::RcFrame& rc);

  const FlightStatus& status() const { return status_; }

  /// The pilot or the ground station selects a mode (PX4 main_state); effective next tick.
  void set_mode(fc::FlightMode m) { failsafe_.set_mode(m); }
  fc::FlightMode mode() const { return failsafe_.mode(); }
  /// A GCS HEARTBEAT arrived at `time_us` (the clock tick() is given): the data link is alive.
  void on_gcs_heartbeat(std::uint64_t time_us) {
    failsafe_in_.gcs_seen = true;
    failsafe_in_.gcs_last_us = time_us;
  }
  const fc::Failsafe& failsafe() const { return failsafe_; }
  /// L1 / TECS / mission internals after the last position-control tick, built on request (the
  /// struct is large: the 50 Hz tick does not pay for it).
  fc::PositionControlStatus position_status() const { return position_.status(); }
  /// The position controller itself (the budget image times its parts on a copy).
  const fc::PositionController& position_controller() const { return position_; }

  /// Counts each task's cost with the board's counter (DWT cycles, QEMU instructions); off by
  /// default.
  void set_cost_reader(CostReader read) { cost_ = read; }
  const PerfCounter& perf(Task t) const { return perf_[static_cast<std::size_t>(t)]; }
  /// One part of the position control per tick (perf(Task::Position) is the two per update).
  const PerfCounter& position_part(PositionPart p) const {
    return position_parts_[static_cast<std::size_t>(p)];
  }
  const AppConfig& config() const { return config_; }
  const ConfigCheck& config_check() const { return config_check_; }
  const fc::FailureSystem& failure() const { return failure_; }
  /// The onboard estimator (runs only on the sensor tick).
  const fc::Ekf& estimator() const { return ekf_; }
  /// The sensor tick's checks (airspeed, baro stuck, GPS loss); their times in status().
  const SensorMonitors& sensor_monitors() const { return monitors_; }
  /// The IMU voters.
  const ImuSelection& imu_selection() const { return imus_; }
  /// The voters' selection and failovers and the estimator's IMU bias resets, built on request
  /// (the 250 Hz tick does not copy them).
  ImuVote imu_vote() const;
  /// One RCAC channel's record of the last tick (z, u, rho, trace P, counters), built on request:
  /// the loggers read it at their own rate, the 250 Hz tick does not pay for it.
  fc::RcacLogRecord rcac_log(fc::RcacAxis axis) const { return rcac_.log(axis); }
  /// Replays a recorded failure timeline instead of sampling (storage owned by the caller).
  fc::TimelineError set_failure_replay(std::span<const fc::FailureTimelineEntry> timeline) {
    return failure_.set_replay(timeline);
  }

 private:
  /// The tick after its input; `state_ok`: the state may reach the controllers.
  fc::ActuatorCommands run(std::uint64_t now_us, const fc::VehicleState& state, bool state_ok,
                           const hal::RcFrame& rc);
  /// The failure chain's step on this tick's RC (first in a tick: both injection points apply
  /// its mask).
  void decide_failures(std::uint64_t now_us, const hal::RcFrame& rc);
  /// The actuator injector on status_.commanded into status_.output, and the failure status.
  void inject_failures();
  /// A disarmed tick: the injector on safe outputs (the chain decided before it), nothing else.
  fc::ActuatorCommands disarmed(std::uint64_t now_us);
  /// hold_integrators: rate integrators at zero and RCAC not adapting (outputs safe).
  void run_attitude(const fc::VehicleState& state, const fc::AttitudeSolution& att, float dt_s,
                    bool hold_integrators);
  /// Feeds the failsafe this tick's RC, state and link times; returns what flies.
  fc::NavState update_failsafe(std::uint64_t now_us, const fc::VehicleState& state, bool finite,
                               const hal::RcFrame& rc);
  /// Starts what a new nav state needs of the position controller (hold, return, resume).
  void apply_nav_state(fc::NavState nav, const fc::VehicleState& state);
  /// One auto-recovery step (NAV_*_ACT 4) before the position control; a new stage is flown.
  void update_recovery(const fc::VehicleState& state, float dt_s);
  /// Flies the recovery's current stage: its loiter point, or the termination request.
  void fly_recovery_stage();
  /// PX4 v1.10's geofence check on the state, and GF_ACTION's hold or return on a new breach.
  void update_geofence(std::uint64_t now_us, const fc::VehicleState& state);
  /// The GPS-failure glide from the sensor checks, and NAV_GPSF_LT's termination request.
  void update_gps_glide(std::uint64_t now_us);
  PerfCounter& counter(Task t) { return perf_[static_cast<std::size_t>(t)]; }

  AppConfig config_;
  fc::PositionController position_;
  fc::AttitudeController attitude_;
  fc::RcacAttitudeAugmentation rcac_;
  fc::Mixer mixer_;
  fc::JointFailureStorage joint_failure_;  ///< lent to failure_ with FW_AF_SNS_EN = 1
  fc::FailureSystem failure_;
  fc::Failsafe failsafe_;
  fc::AutoRecovery recovery_;  ///< the navigator's side of NAV_RCL_ACT / NAV_DLL_ACT = 4
  fc::Ekf ekf_;                ///< statically sized (no heap)
  fc::Geofence fence_{};       ///< empty: only GF_MAX_HOR_DIST / GF_MAX_VER_DIST apply
  fc::GeofenceMonitor geofence_monitor_{};
  FlightStatus status_{};
  ConfigCheck config_check_{};
  std::array<PerfCounter, kTaskCount> perf_{};
  std::array<PerfCounter, kPositionPartCount> position_parts_{};
  std::uint32_t position_update_cost_ = 0;  ///< the update's parts so far, until TECS ran
  bool position_update_open_ = false;       ///< a part ran, the update's TECS did not yet
  bool position_tecs_due_ = false;          ///< L1's part waits for TECS
  CostReader cost_ = nullptr;
  std::uint64_t last_tick_us_ = 0;
  std::uint64_t last_position_us_ = 0;
  std::uint64_t last_navigator_us_ = 0;
  /// The failsafe's inputs, kept up to date every tick (arrival times of RC, GCS, state).
  fc::FailsafeInput failsafe_in_{};
  std::uint64_t state_time_us_ = 0;                   ///< the last counted state's own time stamp
  fc::NavState applied_nav_ = fc::NavState::Mission;  ///< nav state the position control flies
  std::uint8_t failsafe_phase_ = 0;                   ///< tick index modulo kFailsafeDivider
  bool started_ = false;
  SensorMonitors monitors_{};  ///< the sensor tick's checks
  ImuSelection imus_{};        ///< the IMU the estimator flies on
  /// A new IMU was selected: the estimator's bias reset is asked for until it accepts (ekf2's).
  bool imu_bias_reset_due_ = false;
  std::uint32_t imu_bias_resets_ = 0;  ///< the resets it accepted
  bool gps_glide_ = false;             ///< the global position is lost: fly the GPS-failure glide
  std::uint64_t gps_glide_since_us_ = 0;  ///< when the glide last started
};

}  // namespace fw
