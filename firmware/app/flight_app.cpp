// SPDX-License-Identifier: MIT
#include "firmware/app/flight_app.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/app/elapsed_s.hpp"
#include "firmware/app/sensor_failure_input.hpp"
#include "firmware/app/sensor_monitors.hpp"
#include "shared/core/schedule.hpp"

namespace fw {
namespace {

bool finite(const fc::VehicleState& s) {
  return s.q_nb.coeffs().allFinite() && s.rates_b.allFinite() && s.pos_ned.allFinite() &&
         s.vel_ned.allFinite() && s.accel_b.allFinite() && std::isfinite(s.airspeed_ias) &&
         std::isfinite(s.airspeed_tas);
}

float clamp_unit(float v) {
  return std::clamp(v, -1.0F, 1.0F);
}

/// A stick channel, us -> [-1, 1] about 1500 us (0 = absent -> centred).
float stick(std::uint16_t us) {
  return us == 0 ? 0.0F : clamp_unit((static_cast<float>(us) - 1500.0F) * (1.0F / 500.0F));
}

/// PX4 v1.10 fixed-wing Stabilized: roll = y FW_MAN_R_MAX + FW_RSP_OFF, pitch = -x FW_MAN_P_MAX +
/// FW_PSP_OFF, thrust = z. Sticks in AETR order: channel 1 roll (above 1500 us = right), 2 pitch
/// (above 1500 us = stick forward, nose down), 3 throttle (1000-2000 us). A channel beyond the
/// frame's channel_count is absent (centred sticks, throttle off), whatever the array holds.
fc::PositionControlOutput stabilized_setpoint(const hal::RcFrame& rc, const fc::AttitudeConfig& c) {
  const auto channel = [&rc](std::size_t i) -> std::uint16_t {
    return i < rc.channel_count && i < rc.pulse_us.size() ? rc.pulse_us[i] : 0;
  };
  fc::PositionControlOutput out;
  out.roll_sp_rad = stick(channel(0)) * c.man_roll_max_rad + c.roll_sp_offset_rad;
  out.pitch_sp_rad = -stick(channel(1)) * c.man_pitch_max_rad + c.pitch_sp_offset_rad;
  const std::uint16_t thr = channel(fc::kThrottleChannel - 1U);
  out.throttle_sp =
      thr == 0 ? 0.0F : std::clamp((static_cast<float>(thr) - 1000.0F) * 1e-3F, 0.0F, 1.0F);
  return out;
}

/// PX4 v1.10 commander's EKF arming check limits (COM_ARM_EKF_VEL, _POS, _HGT, _YAW defaults).
constexpr float kArmEkfVel = 0.5F;
constexpr float kArmEkfPos = 0.5F;
constexpr float kArmEkfHgt = 1.0F;
constexpr float kArmEkfYaw = 0.5F;

/// The estimator's preflight verdict, in the order PX4 v1.10 reports them.
EstimatorCheck estimator_check(const fc::EkfOutput& e, const fc::EkfStatus& s) {
  if (!e.valid) return EstimatorCheck::NotAligned;
  if (s.filter_fault_flags != 0) return EstimatorCheck::FilterFault;
  if (!(s.vel_test_ratio <= kArmEkfVel) || !(s.pos_test_ratio <= kArmEkfPos) ||
      !(s.hgt_test_ratio <= kArmEkfHgt) || !(s.mag_test_ratio <= kArmEkfYaw)) {
    return EstimatorCheck::InnovationTest;
  }
  return EstimatorCheck::Passed;
}

}  // namespace

FlightApp::FlightApp(const AppConfig& config)
    : config_(config),
      position_(config.position),
      attitude_(config.attitude),
      mixer_(config.mixer),
      failsafe_(config.failsafe),
      recovery_(config.failsafe.recovery),
      ekf_(config.estimator) {
  config_check_.failure = config.failure_table != nullptr
                              ? failure_.configure(config.failure, *config.failure_table)
                              : failure_.configure(config.failure);
  // FW_AF_SNS_EN = 1: the joint chain over actuators and sensors replaces the actuator-only one.
  if (config.sensor_failure.joint &&
      (config_check_.failure.ok() ||
       config_check_.failure.error == fc::FailureTableError::Unreachable)) {
    config_check_.failure = failure_.configure_sensors(config.sensor_failure, joint_failure_);
  }
  // Unreachable states are built and flown (the user's choice, reported by the check).
  if (!config_check_.failure.ok() &&
      config_check_.failure.error != fc::FailureTableError::Unreachable) {
    // Off, on the default rules (which build: the failure tests check them).
    fc::FailureConfig off{};
    off.enabled = false;
    config_check_.failure_fallback = failure_.configure(off);
    status_.config_fault = ConfigFault::FailureTable;
    config_.failure = off;
    config_.failure_table = nullptr;
    config_.sensor_failure.joint = false;
  }
  config_check_.rcac = rcac_.configure(config.rcac, &config_check_.rcac_axis);
  if (config_check_.rcac != fc::RcacConfigError::None) {
    // Both refused: the status names the first, config_check() both.
    if (status_.config_fault == ConfigFault::None) status_.config_fault = ConfigFault::Rcac;
    config_.rcac = fc::RcacAttitudeConfig{};
  }
  config_check_.estimator = ekf_.config_error();
  if (config_check_.estimator != fc::EkfConfigError::None &&
      status_.config_fault == ConfigFault::None) {
    status_.config_fault = ConfigFault::Estimator;
  }
}

fc::MissionCheck FlightApp::load_mission(std::span<const fc::MissionItem> mission) {
  return position_.load_mission(mission);
}

fc::ActuatorCommands FlightApp::tick(std::uint64_t now_us, const fc::VehicleState& state,
                                     const hal::RcFrame& rc) {
  // The chain decides first: the channel injection point (inside run_attitude) and the actuator
  // one both apply this tick's mask.
  decide_failures(now_us, rc);
  return run(now_us, state, finite(state), rc);
}

fc::ActuatorCommands FlightApp::tick(std::uint64_t now_us, SensorInput& sensors,
                                     const hal::RcFrame& rc) {
  // The chain decides before the estimator: the sensor injector attacks this tick's samples, and
  // everything downstream (the voters, the estimator, the checks, the controllers' airspeed) sees
  // the attacked ones.
  decide_failures(now_us, rc);
  {
    // The injection point, on every sensor tick, in the drivers' buffer: a failed sensor's fields
    // only (no copy of the samples); with the actuator-only chain, or no sensor failed, nothing.
    const ScopedCost c(counter(Task::SensorInjector), cost_);
    if (failure_.joint() && failure_.sensor_injector().mask() != 0U) {
      inject_sensor_failures(failure_.sensor_injector(), sensors);
    }
  }
  const SensorInput& in = sensors;
  const fc::ImuSample* imu = nullptr;
  {
    // PX4 v1.10's sensors module in front of ekf2: the voters pick the gyro and accelerometer.
    const ScopedCost c(counter(Task::ImuVote), cost_);
    imu = &imus_.update(now_us, in);
  }
  {
    const ScopedCost c(counter(Task::Estimator), cost_);
    // ekf2's rule: a changed gyro or accelerometer device id asks for the IMU bias reset, again
    // on every update until the filter takes it, before the new sample is fed.
    if (imus_.changed()) imu_bias_reset_due_ = true;
    if (imu_bias_reset_due_ && ekf_.reset_imu_bias()) {
      imu_bias_reset_due_ = false;
      ++imu_bias_resets_;
      monitors_.on_imu_bias_reset();
    }
    feed(ekf_, in, *imu);
  }
  const fc::EkfOutput& e = ekf_.output();
  const fc::EkfStatus& es = ekf_.status();
  status_.estimator_check = estimator_check(e, es);
  status_.estimator_filter_faults = es.filter_fault_flags;
  status_.estimator_resets = es.filter_reset_count;
  // PX4 checks once, when asked to arm, on the ground; in the air it keeps flying whatever the
  // estimator reports (the failsafe's state loss covers an estimate that becomes unusable).
  if (!status_.estimator_armed && status_.estimator_check == EstimatorCheck::Passed && in.landed) {
    status_.estimator_armed = true;
  }
  if (!status_.estimator_armed) return disarmed(now_us);
  fc::VehicleState state = estimated_state(e, in);
  // The sensor checks, and PX4 v1.10's responses: a failed airspeed is dropped (aspd_use_inhibit:
  // TECS without airspeed, the rate loops scaled at trim); a lost global position flies the
  // navigator's GPS-failure glide (in run()); a stale IMU is logged (the voters failed over to
  // the other IMU before the estimator; with one IMU PX4 flies on it), a bias jump too.
  monitors_.update(now_us, in, e, ekf_.state(), es, imus_);
  if (monitors_.airspeed_inhibit()) state.airspeed_valid = false;
  update_gps_glide(now_us);
  status_.sensor_faults = monitors_.faults();
  return run(now_us, state, e.valid && finite(state), rc);
}

ImuVote FlightApp::imu_vote() const {
  ImuVote v;
  v.gyro = static_cast<std::uint8_t>(imus_.gyro().selected());
  v.accel = static_cast<std::uint8_t>(imus_.accel().selected());
  v.failovers = imus_.gyro().failover_count() + imus_.accel().failover_count();
  v.failover_us = std::max(imus_.gyro().last_failover_us(), imus_.accel().last_failover_us());
  v.bias_resets = imu_bias_resets_;
  v.all_failed = imus_.gyro().all_failed() || imus_.accel().all_failed();
  return v;
}

void FlightApp::update_gps_glide(std::uint64_t now_us) {
  const bool was = gps_glide_;
  gps_glide_ = monitors_.gps_failed();
  if (gps_glide_ && !was) gps_glide_since_us_ = now_us;
  // NAV_GPSF_LT: v1.10's navigator then requests termination, which its commander ignores while
  // CBRK_FLIGHTTERM is engaged (its default); logged, the glide goes on.
  const std::uint32_t lt = config_.gps_failure.termination_us;
  if (gps_glide_ && lt != 0 && now_us - gps_glide_since_us_ >= lt &&
      status_.gps_failure_termination_us == 0) {
    status_.gps_failure_termination_us = now_us;
  }
}

void FlightApp::decide_failures(std::uint64_t now_us, const hal::RcFrame& rc) {
  const std::span<const std::uint16_t> channels(
      rc.pulse_us.data(), std::min<std::size_t>(rc.channel_count, rc.pulse_us.size()));
  const ScopedCost c(counter(Task::FailureChain), cost_);
  failure_.decide(now_us, channels);
}

void FlightApp::inject_failures() {
  {
    const ScopedCost c(counter(Task::Injector), cost_);
    status_.output = failure_.inject(status_.commanded);
  }
  status_.failure_state = failure_.state();
  status_.failure_mask = failure_.mask();
  status_.failure_components = failure_.components();
  // The event is some 70 bytes and nearly always empty: copy only when there is or was one.
  if (failure_.event() || status_.failure_event) status_.failure_event = failure_.event();
  status_.failure_switch = failure_.switch_on();
}

fc::ActuatorCommands FlightApp::disarmed(std::uint64_t now_us) {
  const ScopedCost whole(counter(Task::Tick), cost_);
  status_.time_us = now_us;
  status_.commanded = fc::ActuatorCommands{};
  inject_failures();
  // Not started: the first armed tick starts the controllers' clocks (as a power-up would).
  ++status_.tick;
  return status_.output;
}

fc::ActuatorCommands FlightApp::run(std::uint64_t now_us, const fc::VehicleState& state,
                                    bool state_ok, const hal::RcFrame& rc) {
  const ScopedCost whole(counter(Task::Tick), cost_);
  const std::uint64_t tick = status_.tick;
  const float dt_s = started_ ? elapsed_s(now_us, last_tick_us_, fc::kBaseTickUs)
                              : static_cast<float>(fc::kBaseTickUs) * kUsToS;
  status_.time_us = now_us;

  const fc::NavState nav = update_failsafe(now_us, state, state_ok, rc);
  if (!state_ok) {
    // A corrupt state must not reach the integrators: hold the last commands (for at most
    // FW_FS_STATE_T, then the failsafe's safe outputs), count it.
    ++status_.nonfinite_state_count;
  } else {
    if (nav != applied_nav_ && !fc::safe_outputs(nav)) apply_nav_state(nav, state);
    // One attitude conversion per tick, shared by both controllers.
    const fc::AttitudeSolution att = fc::attitude_solution(state.q_nb);
    // This tick's place in the position control's period (fc::due's test, computed once).
    const auto phase =
        static_cast<std::uint32_t>(tick % fc::period_ticks(fc::Stage::PositionControl));
    const std::uint32_t period = fc::stage_def(fc::Stage::PositionControl).period_us;
    // The navigator's step, its own task: L1 flies the setpoints it leaves (on the first tick at
    // once, before both parts).
    if (phase == kNavigatorPhase || !started_) {
      const float dt_nav = started_ ? elapsed_s(now_us, last_navigator_us_, period)
                                    : static_cast<float>(period) * kUsToS;
      const std::uint32_t t0 = cost_ ? cost_() : 0;
      // An update whose TECS never ran (a rejected state on its tick) is counted as it stands.
      if (position_update_open_ && cost_) counter(Task::Position).add(position_update_cost_);
      position_.update_navigator(state, dt_nav);
      last_navigator_us_ = now_us;
      position_update_open_ = true;
      position_tecs_due_ = false;
      if (cost_) {
        position_update_cost_ = cost_() - t0;
        position_parts_[static_cast<std::size_t>(PositionPart::Navigator)].add(
            position_update_cost_);
      }
    }
    if (phase == fc::stage_def(fc::Stage::PositionControl).phase_ticks || !started_) {
      const float dt_pos = started_ ? elapsed_s(now_us, last_position_us_, period)
                                    : static_cast<float>(period) * kUsToS;
      const std::uint32_t t0 = cost_ ? cost_() : 0;
      // L1 twice without TECS between (a rejected state on its tick): the first counted alone.
      if (position_tecs_due_) {
        if (cost_) counter(Task::Position).add(position_update_cost_);
        position_update_cost_ = 0;
      }
      if (fc::auto_recovery(applied_nav_)) update_recovery(state, dt_pos);
      // It runs in every mode, so that a failsafe's hold or return starts from warm states. The
      // state was checked finite above (state_ok): the controller does not check it again.
      const fc::PositionControlOutput& p = position_.update_l1(state, att, dt_pos);
      if (nav != fc::NavState::Stabilized) status_.attitude_sp = p;
      last_position_us_ = now_us;
      position_update_open_ = true;
      position_tecs_due_ = true;
      if (cost_) {
        const std::uint32_t c = cost_() - t0;
        position_update_cost_ += c;
        position_parts_[static_cast<std::size_t>(PositionPart::Lateral)].add(c);
      }
    }
    // TECS on the next tick's state, with the demand of L1's part, its airspeed completed on this
    // state (on the first tick at once: the application starts with a whole setpoint).
    if (position_tecs_due_ && (phase == kPositionTecsPhase || !started_)) {
      const std::uint32_t t0 = cost_ ? cost_() : 0;
      const fc::PositionControlOutput& p = position_.update_longitudinal(state, att);
      if (nav != fc::NavState::Stabilized) status_.attitude_sp = p;
      position_tecs_due_ = false;
      position_update_open_ = false;
      if (cost_) {
        const std::uint32_t c = cost_() - t0;
        position_parts_[static_cast<std::size_t>(PositionPart::Longitudinal)].add(c);
        counter(Task::Position).add(position_update_cost_ + c);
      }
      position_update_cost_ = 0;
    }
    if (phase == kGeofencePhase) update_geofence(now_us, state);
    if (nav == fc::NavState::Stabilized)
      status_.attitude_sp = stabilized_setpoint(rc, config_.attitude);
    // Global position lost (sensor tick): PX4 v1.10's AUTO_LANDGPSFAIL, the navigator's
    // GpsFailure, flies NAV_GPSF_R, NAV_GPSF_P, NAV_GPSF_TR (by default 15 deg, 0, 0: a banked
    // glide), whatever the mission or a failsafe wanted.
    if (gps_glide_ && nav != fc::NavState::Stabilized) {
      status_.attitude_sp = {.roll_sp_rad = config_.gps_failure.roll_rad,
                             .pitch_sp_rad = config_.gps_failure.pitch_rad,
                             .throttle_sp = config_.gps_failure.thrust};
    }
    // With the outputs safe the surfaces do not move: integrating would wind the integrators
    // (and RCAC) up against an error nothing corrects, released as a jolt when flying resumes.
    run_attitude(state, att, dt_s, /*hold_integrators=*/fc::safe_outputs(nav));
  }
  // Safe outputs (termination, lockdown, no state): throttle off, surfaces centred, ahead of the
  // injector, which models the actuators themselves (a stuck surface stays stuck).
  if (fc::safe_outputs(nav)) status_.commanded = fc::ActuatorCommands{};

  // The actuator injector sits after the mixer, before the outputs, and runs on every tick (also
  // on a rejected state) so that the switch acts at once.
  inject_failures();

  last_tick_us_ = now_us;
  started_ = true;
  ++status_.tick;
  return status_.output;
}

fc::NavState FlightApp::update_failsafe(std::uint64_t now_us, const fc::VehicleState& state,
                                        bool finite_state, const hal::RcFrame& rc) {
  // Every tick: a state counts if it is finite and newer than the last one that counted.
  fc::FailsafeInput& in = failsafe_in_;
  if (finite_state && (!in.state_seen || state.time_us > state_time_us_)) {
    in.state_seen = true;
    state_time_us_ = state.time_us;
    in.state_last_us = now_us;
  }
  // The decision at 50 Hz (PX4's commander runs slower still), on the ticks without position
  // control, so that the worst tick does not carry it; and on the first.
  const bool decide = failsafe_phase_ == kFailsafePhase || !started_;
  if (++failsafe_phase_ == kFailsafeDivider) failsafe_phase_ = 0;
  if (!decide) {
    if (status_.failsafe_event) status_.failsafe_event.reset();
    return status_.nav_state;
  }
  // The receiver's latest frame counts if it has channels, is newer than the last one and is not
  // the receiver's failsafe value (PX4 then publishes no manual_control_setpoint: its age grows).
  const std::size_t n = std::min<std::size_t>(rc.channel_count, rc.pulse_us.size());
  if (n != 0 && (!in.rc_seen || rc.time_us > in.rc_last_us) &&
      !fc::rc_failsafe_value(std::span<const std::uint16_t>(rc.pulse_us.data(), n),
                             config_.failsafe)) {
    in.rc_seen = true;
    in.rc_last_us = rc.time_us;
  }
  in.now_us = now_us;
  in.landed = state.landed;
  in.mission_finished = position_.mission_finished();
  in.stay_in_failsafe = recovery_.active() && recovery_.stay_in_failsafe();
  in.flight_termination = recovery_.termination_requested();
  const fc::NavState nav = failsafe_.update(in);
  status_.nav_state = nav;
  status_.failsafe_causes = failsafe_.causes();
  if (failsafe_.event() || status_.failsafe_event) status_.failsafe_event = failsafe_.event();
  return nav;
}

void FlightApp::apply_nav_state(fc::NavState nav, const fc::VehicleState& state) {
  // PX4's navigator modes start afresh on each activation; leaving one ends it.
  if (!fc::auto_recovery(nav)) recovery_.stop();
  switch (nav) {
    case fc::NavState::RcRecover:
      recovery_.start_rc(state.pos_ned.head<2>(), -state.pos_ned.z());
      fly_recovery_stage();
      break;
    case fc::NavState::DataLinkRecover:
      recovery_.start_dl(failsafe_.data_link_loss_count());
      fly_recovery_stage();
      break;
    case fc::NavState::Hold:
      position_.command_hold(state);
      break;
    case fc::NavState::Return:
      position_.command_rtl(state);
      break;
    case fc::NavState::Land:
      position_.command_land(state);
      break;
    case fc::NavState::Mission:
      position_.resume_mission(state);
      break;
    default:
      break;  // Stabilized flies the sticks
  }
  if (nav != fc::NavState::Stabilized) status_.attitude_sp = position_.output();
  applied_nav_ = nav;
  status_.recovery_stage = recovery_.stage();
}

void FlightApp::update_geofence(std::uint64_t now_us, const fc::VehicleState& state) {
  const fc::GeofenceMonitor::Result r = geofence_monitor_.update(
      now_us, fence_, config_.geofence, state.pos_ned.x(), state.pos_ned.y(), -state.pos_ned.z());
  if (!r.checked) return;
  status_.geofence_violated = geofence_monitor_.violated();
  status_.geofence_breaches = geofence_monitor_.breaches();
  status_.geofence_breach_us = geofence_monitor_.last_breach_us();
  if (!r.breach_started) return;
  // PX4 v1.10's commander switches the mode once per breach (warn only reports it); the pilot
  // or the ground station may switch back, and a failsafe still overrides the mode.
  if (config_.geofence.action == fc::GeofenceAction::Hold) failsafe_.set_mode(fc::FlightMode::Hold);
  if (config_.geofence.action == fc::GeofenceAction::Return)
    failsafe_.set_mode(fc::FlightMode::Return);
}

void FlightApp::update_recovery(const fc::VehicleState& state, float dt_s) {
  const fc::RecoveryStage before = recovery_.stage();
  const float acceptance =
      std::max(fc::kLoiterAcceptanceFactor * config_.position.mission.loiter_radius_m,
               position_.l1_switch_distance());
  recovery_.update(dt_s, state.pos_ned.head<2>(), -state.pos_ned.z(), acceptance,
                   config_.position.mission.alt_acceptance_m);
  if (recovery_.stage() != before) fly_recovery_stage();
}

void FlightApp::fly_recovery_stage() {
  status_.recovery_stage = recovery_.stage();
  switch (recovery_.stage()) {
    case fc::RecoveryStage::RcLoiter:
    case fc::RecoveryStage::CommsHold:
    case fc::RecoveryStage::AirfieldHome:
      position_.command_hold_at(recovery_.target().ne, recovery_.target().alt_m);
      break;
    case fc::RecoveryStage::None:
    case fc::RecoveryStage::Terminate:  // the failsafe's next decision terminates
      break;
  }
}

void FlightApp::run_attitude(const fc::VehicleState& state, const fc::AttitudeSolution& att,
                             float dt_s, bool hold_integrators) {
  using fc::RcacAxis;
  const fc::AttitudeMeasurement m = fc::attitude_measurement(state, att);
  const fc::PositionControlOutput& p = status_.attitude_sp;
  const bool reset = p.reset_integrals || hold_integrators;
  const fc::AttitudeSetpoint sp{p.roll_sp_rad, p.pitch_sp_rad, p.throttle_sp,
                                reset,         true,           p.reset_roll_integral};
  // RCAC adapts only in flight: while waiting for launch the PX4 integrators are held at zero too.
  const bool adapt = config_.rcac.enabled && !reset && !state.landed;

  // Angle loops (paper eqs. rcacptch/rcacroll): Euler-rate setpoint = k (sp - measured) + u, no
  // alpha (only the rate loops mix alpha * PID + u).
  PerfCounter& rcac_cost = counter(Task::Rcac);
  PerfCounter& law_cost = counter(Task::Attitude);
  fc::AngleAugmentation ua;
  std::uint32_t rcac_total = 0;
  std::uint32_t law_total = 0;
  // Two stages of each kind interleave, so costs are summed here and counted once per tick.
  const auto timed = [this](std::uint32_t& total, auto&& f) {
    const std::uint32_t t0 = cost_ ? cost_() : 0;
    f();
    if (cost_) total += cost_() - t0;
  };
  timed(rcac_total, [&] {
    ua = rcac_.angle_step({.roll = {.error = sp.roll_rad - m.roll_rad, .setpoint = sp.roll_rad},
                           .pitch = {.error = sp.pitch_rad - m.pitch_rad, .setpoint = sp.pitch_rad},
                           .dt_s = dt_s,
                           .enabled = adapt});
  });
  fc::AngleLoopOutput a;
  fc::RateLoopOutput r;
  timed(law_total, [&] {
    a = attitude_.angle_step(sp, m, ua);
    // Rate loops (paper eq. rcacacc): out = alpha * PID + u_omega.
    r = attitude_.rate_step(a.body_rate_sp, sp, m, a.airspeed, dt_s);
  });
  fc::ControlDemand u = r.pid;
  timed(rcac_total, [&] {
    const fc::RateAugment ur =
        rcac_.rate_step({.p = {.error = r.rate_error.x(), .setpoint = a.body_rate_sp.x()},
                         .q = {.error = r.rate_error.y(), .setpoint = a.body_rate_sp.y()},
                         .r = {.error = r.rate_error.z(), .setpoint = a.body_rate_sp.z()},
                         .dt_s = dt_s,
                         .enabled = adapt});
    u.roll = clamp_unit(fc::rcac_mix(rcac_.alpha(RcacAxis::RollRate), r.pid.roll, ur.u_p));
    u.pitch = clamp_unit(fc::rcac_mix(rcac_.alpha(RcacAxis::PitchRate), r.pid.pitch, ur.u_q));
    u.yaw = clamp_unit(fc::rcac_mix(rcac_.alpha(RcacAxis::YawRate), r.pid.yaw, ur.u_r));
  });
  timed(law_total, [&] { status_.demand = attitude_.finalize(u, a.airspeed); });
  if (cost_) {
    rcac_cost.add(rcac_total);
    law_cost.add(law_total);
  }
  {
    const ScopedCost c(counter(Task::Mixer), cost_);
    // The channel injection point (FW_AF_INJECT = 1), pass-through otherwise.
    status_.commanded = mixer_.mix(failure_.inject_channels(status_.demand));
  }

  status_.euler_rate_sp = a.euler_rate_sp;
  status_.body_rate_sp = a.body_rate_sp;
  status_.pid = r.pid;
  status_.rcac_active = adapt;
}

}  // namespace fw
