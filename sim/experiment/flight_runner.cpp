// SPDX-License-Identifier: MIT
#include "sim/experiment/flight_runner.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "firmware/app/param_table.hpp"
#include "shared/core/schedule.hpp"
#include "shared/params/param_store.hpp"
#include "shared/ulog/file_sink.hpp"
#include "shared/ulog/flight_log.hpp"
#include "sim/dtw/track_comparison.hpp"
#include "sim/experiment/controller_spec.hpp"
#include "sim/experiment/experiment_summary.hpp"
#include "sim/experiment/track_metrics.hpp"
#include "sim/physics/airframe.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace sim::experiment {

namespace {

struct TrackSample {
  double t_s;
  double north_m;
  double east_m;
  double alt_m;
  std::uint8_t mask;
  std::size_t item;  ///< mission item being flown to
};

/// Ticks between samples for a rate, at least 1.
std::uint64_t divider_for(double rate_hz, std::uint64_t tick_rate_hz) {
  return std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(static_cast<double>(tick_rate_hz) / rate_hz)));
}

void set_params(fc::ParamStore& params, const std::string& what, const ParamList& list,
                std::uint32_t af_seed) {
  // The SITL airframe's own settings first (launch detection, cruise throttle), then the design's
  // (common, controller, failure profile, condition: flight_params).
  const fc::ParamBatchResult base = params.set_all(sitl::sitl_param_overrides());
  if (base.error != fc::ParamError::None) {
    throw std::runtime_error(fmt::format("SITL parameter {}: {}",
                                         sitl::sitl_param_overrides()[base.index].name,
                                         fc::to_string(base.error)));
  }
  for (const auto& [name, value] : list) {
    const fc::ParamError e = params.set(name, static_cast<float>(value));
    if (e != fc::ParamError::None) {
      throw std::runtime_error(fmt::format("{}: {} = {}: {}", what, name, value, fc::to_string(e)));
    }
  }
  const fc::ParamError e = params.set("FW_AF_SEED", static_cast<float>(af_seed));
  if (e != fc::ParamError::None)
    throw std::runtime_error(fmt::format("FW_AF_SEED = {}: {}", af_seed, fc::to_string(e)));
}

/// Logs one tick of the flight application and the true state.
class UlogRecorder {
 public:
  UlogRecorder(const std::filesystem::path& path, const fc::ParamStore& params) : path_(path) {
    if (!file_.open(path.string()))
      throw std::runtime_error(fmt::format("{}: cannot create", path.string()));
    fc::ulog::FlightLogInfo info;
    info.log_type = "flight";
    info.rcac_channels = fc::ulog::FlightLog::kMaxRcacChannels;
    if (log_.begin(0, info, &params) != fc::ulog::WriteError::None) {
      throw std::runtime_error(fmt::format("{}: cannot write the ULog header", path.string()));
    }
  }

  /// `v` is the true state after the tick's physics steps, at `state_us`; the app's topics carry
  /// the tick's own time.
  void sample(const fw::FlightApp& app, const fc::VehicleState& v, std::uint64_t state_us,
              const fc::ActuatorCommands& held, std::uint32_t transitions) {
    const fw::FlightStatus& s = app.status();
    const std::uint64_t t = s.time_us;
    fc::ulog::VehicleAttitude att;
    att.timestamp = state_us;
    att.rollspeed = v.rates_b.x();
    att.pitchspeed = v.rates_b.y();
    att.yawspeed = v.rates_b.z();
    att.q = {v.q_nb.w(), v.q_nb.x(), v.q_nb.y(), v.q_nb.z()};
    log_.log(att);
    fc::ulog::VehicleAttitudeSetpoint sp;
    sp.timestamp = t;
    sp.roll_body = s.attitude_sp.roll_sp_rad;
    sp.pitch_body = s.attitude_sp.pitch_sp_rad;
    sp.yaw_body = s.attitude_sp.yaw_sp_rad;
    sp.thrust_body = {s.attitude_sp.throttle_sp, 0.0F, 0.0F};
    log_.log(sp);
    fc::ulog::VehicleLocalPosition pos;
    pos.timestamp = state_us;
    pos.x = v.pos_ned.x();
    pos.y = v.pos_ned.y();
    pos.z = v.pos_ned.z();
    pos.vx = v.vel_ned.x();
    pos.vy = v.vel_ned.y();
    pos.vz = v.vel_ned.z();
    log_.log(pos);
    fc::ulog::Airspeed as;
    as.timestamp = state_us;
    as.indicated_airspeed_m_s = v.airspeed_ias;
    as.true_airspeed_m_s = v.airspeed_tas;
    as.air_temperature_celsius = 15.0F;  // ISA sea level: the simulator has no temperature model
    as.confidence = v.airspeed_valid ? 1.0F : 0.0F;
    log_.log(as);
    fc::ulog::ActuatorOutputs out;
    out.timestamp = t;
    out.output = s.commanded.value;
    log_.log(out, fc::ulog::ActuatorOutputs::kCommanded);
    out.output = s.output.value;
    log_.log(out, fc::ulog::ActuatorOutputs::kApplied);
    failure(s, held, transitions);
    // One rcac_status instance per RCAC channel, in fc::RcacAxis order; the channel field names it.
    for (std::uint8_t c = 0; c < fc::ulog::FlightLog::kMaxRcacChannels && c < fc::kRcacAxisCount;
         ++c) {
      const fc::RcacLogRecord r = app.rcac_log(static_cast<fc::RcacAxis>(c));
      fc::ulog::RcacStatus st;
      st.timestamp = t;
      st.z = r.z;
      st.u = r.u;
      st.rho = r.rho;
      st.trace_p = r.trace_p;
      st.resets = r.resets;
      st.channel = c;
      log_.log(st);
    }
  }

  void failure(const fw::FlightStatus& s, const fc::ActuatorCommands& held,
               std::uint32_t transitions) {
    fc::ulog::FailureState f;
    f.timestamp = s.time_us;
    f.transitions = transitions;
    f.held_value = held.value;
    f.state_index = s.failure_state;
    f.failed_mask = s.failure_mask;
    log_.log(f);
  }

  void text(std::uint64_t t_us, const std::string& msg) {
    log_.log_text(fc::ulog::LogLevel::Warning, t_us, msg);
  }

  /// Closes the file; throws if any write failed.
  void finish() {
    if (!file_.close()) throw std::runtime_error(fmt::format("{}: write failed", path_.string()));
  }

 private:
  std::filesystem::path path_;
  fc::ulog::FileSink file_;
  fc::ulog::FlightLog log_{file_.sink()};
};

std::string track_csv(const std::vector<TrackSample>& track) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "t_s,north_m,east_m,alt_m,failure_mask,item\n");
  for (const TrackSample& s : track) {
    fmt::format_to(std::back_inserter(b), "{:.3f},{:.3f},{:.3f},{:.3f},{},{}\n", s.t_s, s.north_m,
                   s.east_m, s.alt_m, s.mask, s.item);
  }
  return fmt::to_string(b);
}

}  // namespace

FlightResult fly_flight(const ExperimentDesign& design, const FlightSpec& flight,
                        const ExperimentPlan& plan, const std::filesystem::path& flights_dir) {
  const std::vector<ResolvedController> controllers = resolve_controllers(design);
  const ResolvedController& controller = controllers.at(flight.controller);
  const ConditionDef& condition = design.conditions.at(flight.condition);

  FlightResult r;
  r.id = flight_id(design, flight);
  r.controller = controller.name;
  r.condition = condition.name;
  r.seed = flight.seed;
  r.failure_seed = failure_seed(flight.seed);

  fc::ParamStore params{fw::kParamTable};
  set_params(params, fmt::format("{} in {}", controller.name, condition.name),
             flight_params(design, controller, flight.condition), r.failure_seed);
  std::unique_ptr<sitl::FlightAppAutopilot> autopilot_owner;
  try {
    autopilot_owner = std::make_unique<sitl::FlightAppAutopilot>(params, plan.mission);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  sitl::FlightAppAutopilot& autopilot = *autopilot_owner;

  sitl::Scenario sc;
  sc.seed = flight.seed;
  sc.duration_s = design.duration_s;
  sc.wind_ned = {design.wind_north_m_s, design.wind_east_m_s, 0.0};
  sc.turbulence_w20_m_s = design.turbulence_w20_m_s;
  sc.failure_switch_channel = static_cast<std::size_t>(params.get_int("FW_AF_RC_CHAN"));
  if (condition.failure) {
    // On from failure_on_s to past the end: the same window for every controller of this seed.
    const auto on_us = static_cast<std::uint64_t>(std::llround(design.failure_on_s * 1e6));
    const auto off_us =
        static_cast<std::uint64_t>(std::llround(design.duration_s * 1e6)) + 1'000'000U;
    sc.failure_switch.push_back({on_us, off_us});
  }
  const std::uint64_t tick_hz = sc.physics_rate_hz / sc.control_divider;
  const std::uint64_t ulog_div = divider_for(design.ulog_rate_hz, tick_hz);
  const std::uint64_t track_div = divider_for(design.track_rate_hz, tick_hz);

  const std::filesystem::path ulog_path = flights_dir / (r.id + ".ulg");
  const std::filesystem::path ulog_tmp = flights_dir / (r.id + ".ulg.tmp");
  UlogRecorder ulog{ulog_tmp, params};

  const Airframe airframe = default_airframe();
  sitl::SitlRunner runner(sc, airframe, autopilot, plan.mission);
  std::vector<TrackSample> track;
  std::uint64_t ticks = 0;
  std::uint32_t transitions = 0;
  bool running = true;
  while (running) {
    running = runner.step();
    const fw::FlightStatus& s = autopilot.app().status();
    const TruthState& truth = runner.truth();
    // Every chain step is an event; the timeline keeps the ones that change the failure state.
    const bool changed =
        s.failure_event && (s.failure_event->transition.from != s.failure_event->transition.to ||
                            s.failure_event->transition.kind != fc::ChainEventKind::Step);
    if (changed) {
      ++transitions;
      const double t_s = static_cast<double>(s.time_us) * 1e-6;
      r.timeline.push_back({t_s, s.failure_event->transition.to, s.failure_event->transition.mask});
      ulog.failure(s, autopilot.app().failure().held(), transitions);
      ulog.text(s.time_us,
                fmt::format("failure: state {} -> {}, failed {}", s.failure_event->transition.from,
                            s.failure_event->transition.to,
                            mask_names(s.failure_event->transition.mask)));
    }
    if (s.failsafe_event) {
      // Failsafe entries and exits (fc::Failsafe): what flies, and which losses are in force.
      const fc::FailsafeEvent& e = *s.failsafe_event;
      ulog.text(e.time_us,
                fmt::format("failsafe: {} -> {}, lost{}{}{}{}", fc::to_string(e.from),
                            fc::to_string(e.to), e.causes_after == 0 ? " nothing" : "",
                            (e.causes_after & fc::failsafe_cause::kRcLoss) ? " rc" : "",
                            (e.causes_after & fc::failsafe_cause::kDataLinkLoss) ? " datalink" : "",
                            (e.causes_after & fc::failsafe_cause::kStateLoss) ? " state" : ""));
    }
    if (ticks % ulog_div == 0) {
      ulog.sample(autopilot.app(), sitl::to_vehicle_state(truth, truth.in_contact), runner.now_us(),
                  autopilot.app().failure().held(), transitions);
    }
    if (ticks % track_div == 0 || !running) {
      track.push_back({static_cast<double>(runner.now_us()) * 1e-6, truth.pos_ned.x(),
                       truth.pos_ned.y(), -truth.pos_ned.z(), s.failure_mask,
                       autopilot.status().mission_index});
    }
    ++ticks;
  }
  const sitl::FlightSummary& sum = runner.summary();
  r.end_reason = std::string(sitl::to_string(sum.end));
  r.duration_s = sum.duration_s;
  r.distance_m = sum.distance_m;
  r.mission_finished = sum.mission_finished;
  r.mission_index = sum.mission_index;
  r.track_points = track.size();
  if (sum.end != sitl::FlightEnd::Fault) {
    std::vector<LegSample> legs;
    legs.reserve(track.size());
    for (const TrackSample& p : track) legs.push_back({p.t_s, {p.north_m, p.east_m}, p.item});
    std::size_t first_waypoint = 0;
    while (first_waypoint < plan.mission.size() &&
           plan.mission[first_waypoint].command == fc::MissionCommand::Takeoff) {
      ++first_waypoint;
    }
    // An onset: an actuator fails that was not failed just before.
    std::vector<double> onsets;
    std::uint8_t prev = 0;
    for (const TimelineEvent& e : r.timeline) {
      if ((e.mask & static_cast<std::uint8_t>(~prev)) != 0) onsets.push_back(e.t_s);
      prev = e.mask;
    }
    const TrackMetrics m = track_metrics(legs, plan.polyline, first_waypoint, onsets);
    r.rms_xtrack_m = m.rms_xtrack_m;
    r.max_xtrack_m = m.max_xtrack_m;
    r.off_track_fraction = m.off_track_fraction;
    r.onset_deviation_m = m.onset_deviation_m;
    r.onsets = m.onsets;
  }
  if (sum.end == sitl::FlightEnd::Crash) {
    r.outcome = FlightOutcome::Crash;
    r.crash_time_s = sum.duration_s;
    r.crash_state = autopilot.app().status().failure_state;
    r.crash_mask = autopilot.app().status().failure_mask;
    ulog.text(runner.now_us(), fmt::format("crash at {:.2f} s", sum.duration_s));
  } else if (sum.end == sitl::FlightEnd::Fault) {
    r.outcome = FlightOutcome::Fault;
  } else {
    std::vector<Point2> xy;
    xy.reserve(track.size());
    for (const TrackSample& p : track) xy.push_back({p.north_m, p.east_m});
    const DtwResult d = compare_track_to_plan(xy, plan.polyline);
    r.dtw_m = d.distance_m;
    r.dtw_norm_m = d.mean_deviation_m();
    r.dtw_path_length = d.path_length;
  }
  ulog.finish();
  std::filesystem::rename(ulog_tmp, ulog_path);
  write_file_atomically(flights_dir / (r.id + ".csv"), track_csv(track));
  write_file_atomically(flights_dir / (r.id + ".json"), to_json(r).dump(1) + "\n");
  return r;
}

}  // namespace sim::experiment
