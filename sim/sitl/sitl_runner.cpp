// SPDX-License-Identifier: MIT
#include "sim/sitl/sitl_runner.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/physics/atmosphere.hpp"
#include "sim/sitl/estimator_feed.hpp"

namespace sim::sitl {
namespace {

// Independent streams per consumer, so turning one noise source off keeps the others' draws.
constexpr std::uint64_t kWindStream = 0x57494E44ULL;
constexpr std::uint64_t kSensorStream = 0x53454E53ULL;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("scenario: " + what);
}

/// Distance from p to the segment ab (north/east only), m.
double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

SensorSuite::Config sensor_config(const Scenario& s) {
  SensorSuite::Config c;
  c.noise = s.sensor_noise;
  c.home_alt_msl_m = s.home_alt_msl_m;
  return c;
}

fc::VehicleState to_vehicle_state(const TruthState& t, bool landed) {
  fc::VehicleState s;
  s.time_us = t.time_us;
  s.q_nb = t.q_nb.cast<float>();
  s.rates_b = t.rates_frd.cast<float>();
  s.pos_ned = t.pos_ned.cast<float>();
  s.vel_ned = t.vel_ned.cast<float>();
  s.accel_b = t.accel_frd.cast<float>();
  s.airspeed_ias = static_cast<float>(t.airspeed_ias);
  s.airspeed_tas = static_cast<float>(t.airspeed_tas);
  s.airspeed_valid = std::isfinite(t.airspeed_ias);
  s.landed = landed;
  return s;
}

SitlRunner::SitlRunner(const Scenario& scenario, const Airframe& airframe, Autopilot& autopilot,
                       std::span<const fc::MissionItem> mission, CsvLogWriter* log)
    : sc_(scenario),
      autopilot_(autopilot),
      sensor_autopilot_(dynamic_cast<SensorAutopilot*>(&autopilot)),
      mission_(mission.begin(), mission.end()),
      log_(log),
      model_(airframe, scenario.home_alt_msl_m),
      wind_(scenario.wind_ned, scenario.turbulence_w20_m_s, scenario.seed ^ kWindStream),
      sensors_(sensor_config(scenario), scenario.seed ^ kSensorStream),
      rc_(scenario.failure_switch, scenario.failure_switch_channel) {
  if (scenario.servo_pwm) pwm_.emplace(*scenario.servo_pwm);
  require(sc_.physics_rate_hz >= 100 && sc_.physics_rate_hz <= 100'000 &&
              1'000'000 % sc_.physics_rate_hz == 0,
          "physics_rate_hz must divide 1000000 and lie in [100, 100000], got " +
              std::to_string(sc_.physics_rate_hz));
  require(sc_.control_divider >= 1, "control_divider must be >= 1");
  require(sc_.log_divider >= 1, "log_divider must be >= 1");
  require(std::isfinite(sc_.duration_s) && sc_.duration_s > 0.0, "duration_s must be > 0");
  require(sc_.wind_ned.allFinite(), "wind must be finite");
  require(std::isfinite(sc_.turbulence_w20_m_s) && sc_.turbulence_w20_m_s >= 0.0,
          "turbulence W20 must be >= 0");
  require(sc_.state_source == StateSource::Truth || sc_.launch == LaunchMode::Catapult,
          "state_source estimate needs the catapult launch (the estimator aligns on the ground)");
  require(sc_.state_source == StateSource::Truth || sensor_autopilot_ != nullptr,
          "state_source estimate needs an autopilot with an onboard estimator (the flight "
          "application); fly this one on truth");
  physics_dt_us_ = 1'000'000 / sc_.physics_rate_hz;
  end_us_ = static_cast<std::uint64_t>(std::llround(sc_.duration_s * 1e6));

  const Eigen::Quaterniond q = Eigen::AngleAxisd(sc_.launch_heading_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(sc_.launch_pitch_rad, Eigen::Vector3d::UnitY());
  InitialState init;
  init.q_nb = q;
  if (sc_.launch == LaunchMode::InAir) {
    require(sc_.in_air_alt_m > 2.0, "in_air_alt_m must be > 2 m");
    init.pos_ned = {0.0, 0.0, -sc_.in_air_alt_m};
    init.vel_ned = q * Eigen::Vector3d(sc_.in_air_speed_m_s, 0.0, 0.0);
    init.rotor_throttle = sc_.in_air_throttle;
  } else {
    require(sc_.catapult_accel_m_s2 >= 0.0 && sc_.catapult_duration_s >= 0.0,
            "catapult values must be >= 0");
    catapult_on_us_ = static_cast<std::uint64_t>(std::llround(sc_.launch_time_s * 1e6));
    catapult_off_us_ =
        catapult_on_us_ + static_cast<std::uint64_t>(std::llround(sc_.catapult_duration_s * 1e6));
  }
  model_.reset(init);
  // On its launcher until the catapult fires: held, as a rail's hold-back holds an airframe
  // whose motor runs at idle (PX4 gives FW_THR_IDLE before the launch is detected).
  if (sc_.launch == LaunchMode::Catapult && catapult_on_us_ > 0) model_.set_held(true);
  last_pos_ = model_.truth().pos_ned;
  launch_ne_ = last_pos_.head<2>();
  while (first_waypoint_ < mission_.size() &&
         mission_[first_waypoint_].command == fc::MissionCommand::Takeoff) {
    ++first_waypoint_;
  }
}

void SitlRunner::end(FlightEnd why) {
  ended_ = true;
  summary_.end = why;
  summary_.crashed = why == FlightEnd::Crash;
}

void SitlRunner::track_cross_track(const AutopilotStatus& st) {
  // The planned path as flown: from the launch point to the first waypoint, then from each item
  // flown to the next one the mission goes to (a DO_JUMP's target included; DO items have no
  // position). Measured once the take-off items are done (the climb-out is not path following).
  if (first_waypoint_ >= mission_.size() || st.mission_index < first_waypoint_ ||
      st.mission_index >= mission_.size()) {
    return;
  }
  const auto ne = [this](std::size_t i) {
    return Eigen::Vector2d(mission_[i].north_m, mission_[i].east_m);
  };
  if (st.mission_index != leg_to_) {
    const bool first = leg_to_ >= mission_.size();
    if (first || fc::is_flown(mission_[leg_to_].command)) {
      for (std::size_t k = flown_.size() - 1; k > 0; --k) flown_[k] = flown_[k - 1];
      flown_[0] = first ? launch_ne_ : ne(leg_to_);
      flown_count_ = std::min(flown_count_ + 1, flown_.size());
    }
    leg_to_ = st.mission_index;
  }
  if (!fc::is_flown(mission_[leg_to_].command)) return;
  // The legs around the one being flown (two before it, it, and the next in the list): the
  // nearest part of the path without scanning a long mission every tick.
  const Eigen::Vector2d p = model_.position_ned().head<2>();
  double best = segment_distance(p, flown_[0], ne(leg_to_));
  for (std::size_t k = 1; k < flown_count_; ++k)
    best = std::min(best, segment_distance(p, flown_[k], flown_[k - 1]));
  if (leg_to_ + 1 < mission_.size() && fc::is_flown(mission_[leg_to_ + 1].command)) {
    best = std::min(best, segment_distance(p, ne(leg_to_), ne(leg_to_ + 1)));
  }
  summary_.max_cross_track_m = std::max(summary_.max_cross_track_m, best);
}

bool SitlRunner::step() {
  if (ended_) return false;
  const std::uint64_t now = clock_.now_us();
  const double control_dt = static_cast<double>(physics_dt_us_ * sc_.control_divider) * 1e-6;
  const TruthState& truth = model_.truth();

  rc_.update(now);
  hal::RcFrame frame;
  rc_.latest(frame);
  const SensorSample& sensed =
      sensors_.update(truth, summary_.control_ticks == 0 ? 0.0 : control_dt);
  const bool landed = truth.in_contact || -truth.pos_ned.z() < model_.rest_height_m() + 0.05;
  // The stand-in for a land detector is the simulator's ground contact, in both modes.
  fc::ActuatorCommands cmd{};
  if (sc_.state_source == StateSource::Estimate) {
    // The drivers' buffer of this tick, which the autopilot may attack in place; the log
    // records `sensed`, the simulated sensors' own samples.
    fw::SensorInput in = sensor_input(sensed, control_dt, landed);
    cmd = sensor_autopilot_->tick(now, in, frame);
  } else {
    cmd = autopilot_.tick(now, to_vehicle_state(truth, landed), frame);
  }
  // Read once a tick: the physics steps below do not change the autopilot.
  const AutopilotStatus status = autopilot_.status();
  if (pwm_) {
    const fc::PwmFrame pulses = pwm_->map(cmd, /*armed=*/!status.outputs_safe);
    for (std::size_t ch = 0; ch < pulses.pulse_us.size(); ++ch)
      sink_.set_pulse_us(ch, pulses.pulse_us[ch]);
    sink_.commit();
  } else {
    sink_.write(cmd);
  }

  if (log_ != nullptr && summary_.control_ticks % sc_.log_divider == 0) {
    log_->write(LogRow{&truth, &sensed, cmd, model_.actuator_state(), rc_.switch_on(),
                       status.failure_mask, status.mission_index});
  }
  ++summary_.control_ticks;

  const double dt = static_cast<double>(physics_dt_us_) * 1e-6;
  const double catapult_force = model_.airframe().mass_kg * sc_.catapult_accel_m_s2;
  // The wind of this control period (WindField says why its rate suffices).
  const Eigen::Vector3d wind =
      wind_.step(-truth.pos_ned.z(), truth.airspeed_tas, truth.q_nb, control_dt);
  for (std::uint32_t k = 0; k < sc_.control_divider; ++k) {
    const std::uint64_t t = clock_.now_us();
    const bool catapult =
        sc_.launch == LaunchMode::Catapult && t >= catapult_on_us_ && t < catapult_off_us_;
    if (model_.held() && t >= catapult_on_us_) model_.set_held(false);  // the catapult fires
    model_.set_external_force_frd(catapult ? Eigen::Vector3d(catapult_force, 0.0, 0.0)
                                           : Eigen::Vector3d::Zero());
    clock_.advance_us(physics_dt_us_);
    ++summary_.physics_steps;
    if (!model_.step(sink_.latched(), wind, dt, clock_.now_us())) {
      ++summary_.faults;
      end(FlightEnd::Fault);
      break;
    }
    const Eigen::Vector3d& p = model_.position_ned();
    summary_.distance_m += (p - last_pos_).norm();
    last_pos_ = p;
    summary_.max_alt_m = std::max(summary_.max_alt_m, -p.z());
    if (model_.ground_event() != GroundEvent::None) {
      const GroundContact& g = model_.ground_contact();
      summary_.contact_ground_speed_m_s = g.ground_speed_m_s;
      summary_.contact_sink_m_s = g.sink_m_s;
      summary_.contact_bank_deg = g.bank_rad * 180.0 / std::numbers::pi;
    }
    if (model_.ground_event() == GroundEvent::Crash) {
      end(FlightEnd::Crash);
      break;
    }
    if (model_.ground_event() == GroundEvent::Touchdown) {
      end(FlightEnd::Touchdown);
      break;
    }
  }
  summary_.duration_s = static_cast<double>(clock_.now_us()) * 1e-6;
  summary_.mission_index = status.mission_index;
  summary_.mission_finished = status.mission_finished;
  track_cross_track(status);
  if (!ended_) {
    if (sc_.stop_when_mission_finished && summary_.mission_finished) {
      end(FlightEnd::MissionFinished);
    } else if (clock_.now_us() >= end_us_) {
      end(FlightEnd::DurationElapsed);
    }
  }
  return !ended_;
}

FlightSummary SitlRunner::run() {
  while (step()) {
  }
  return summary_;
}

}  // namespace sim::sitl
