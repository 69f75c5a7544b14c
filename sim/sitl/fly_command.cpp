// SPDX-License-Identifier: MIT
// `fwsim fly`: one SITL flight of a mission with a seed; writes a CSV log and prints a summary.
#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/app/param_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"
#include "sim/cli/switch_windows.hpp"
#include "sim/experiment/experiment_plan.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"
#include "sim/physics/airframe_loader.hpp"
#include "sim/sitl/basic_autopilot.hpp"
#include "sim/sitl/environment_limits.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/missions.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace {

struct FlyOptions {
  std::int64_t seed = 1;  ///< signed, so that "-1" is rejected rather than read as 2^64 - 1
  std::string plan = "rect";
  std::string log;
  std::string airframe;
  double duration_s = 300.0;
  std::vector<double> wind{0.0, 0.0, 0.0};
  double turbulence = 0.0;
  bool no_noise = false;
  std::vector<std::string> failure_switch;
  std::string launch = "catapult";
  std::uint32_t physics_rate_hz = 1000;
  std::string autopilot = "app";
  std::vector<std::string> params;
  std::string failure_table;
  std::string state;  ///< empty: the default rule (see state_for)
};

/// What the flight flies on, and why when the user did not say: the onboard estimate by default
/// (as on a board); an in-air start and the basic autopilot can only fly on the true state (the
/// estimator aligns on the ground; the basic autopilot has none), so truth is their default and
/// the summary says so. An explicit --state estimate with either is refused.
struct StateChoice {
  sim::sitl::StateSource source = sim::sitl::StateSource::Estimate;
  std::string name = "estimate";
  std::string why;  ///< why the default is truth; empty otherwise
};

StateChoice state_for(const FlyOptions& o) {
  const bool in_air = o.launch == "air";
  const bool basic = o.autopilot == "basic";
  StateChoice c;
  if (o.state.empty()) {
    if (!in_air && !basic) return c;
    c.source = sim::sitl::StateSource::Truth;
    c.name = "truth";
    c.why = in_air ? "the default for --launch air: the estimator aligns on the ground"
                   : "the default for --autopilot basic: it has no estimator";
  } else if (o.state == "estimate") {
    if (in_air)
      throw sim::cli::CommandError{
          2, "--state estimate: the estimator aligns on the ground; it needs --launch catapult"};
    if (basic)
      throw sim::cli::CommandError{
          2, "--state estimate: the basic autopilot has no estimator; it needs --state truth"};
  } else if (o.state == "truth") {
    c.source = sim::sitl::StateSource::Truth;
    c.name = "truth";
  } else {
    throw sim::cli::CommandError{2, "--state '" + o.state + "': expected truth or estimate"};
  }
  return c;
}

void run_fly(const FlyOptions& o) {
  if (o.seed < 0) throw sim::cli::CommandError{2, fmt::format("--seed {}: must be >= 0", o.seed)};
  if (!(std::isfinite(o.turbulence) && o.turbulence >= 0.0 &&
        o.turbulence <= sim::sitl::kMaxTurbulenceW20_m_s)) {
    throw sim::cli::CommandError{
        2, fmt::format("--turbulence {}: W20 must be in [0, {}] m/s (severe)", o.turbulence,
                       sim::sitl::kMaxTurbulenceW20_m_s)};
  }
  if (!(std::isfinite(o.wind[0]) && std::isfinite(o.wind[1]) && std::isfinite(o.wind[2]) &&
        std::hypot(o.wind[0], o.wind[1], o.wind[2]) <= sim::sitl::kMaxWind_m_s)) {
    throw sim::cli::CommandError{
        2, fmt::format("--wind {} {} {}: the speed must be at most {} m/s (FW_AIRSPD_MAX)",
                       o.wind[0], o.wind[1], o.wind[2], sim::sitl::kMaxWind_m_s)};
  }
  // The experiment's plans: hilbert, the built-in missions, or a QGroundControl .plan file. The
  // flight application checks the mission with the flight's own parameters (--param FW_LND_*);
  // the basic autopilot flies PX4 v1.10's defaults.
  std::vector<fc::MissionItem> mission;
  fc::Geofence fence;
  fc::RallyPoints rally;
  try {
    sim::experiment::ExperimentPlan plan = sim::experiment::load_experiment_plan(
        o.plan, o.autopilot == "app" ? sim::PlanCheck::Caller : sim::PlanCheck::Defaults);
    mission = std::move(plan.mission);
    fence = plan.fence;
    rally = plan.rally;
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, fmt::format("--plan '{}': {}", o.plan, e.what())};
  }
  sim::Airframe airframe = sim::default_airframe();
  if (!o.airframe.empty()) {
    try {
      airframe = sim::load_airframe(o.airframe);
    } catch (const sim::AirframeError& e) {
      throw sim::cli::CommandError{2, std::string("--airframe: ") + e.what()};
    }
  }
  sim::sitl::Scenario sc;
  sc.seed = static_cast<std::uint64_t>(o.seed);
  sc.duration_s = o.duration_s;
  sc.wind_ned = {o.wind[0], o.wind[1], o.wind[2]};
  sc.turbulence_w20_m_s = o.turbulence;
  sc.sensor_noise = !o.no_noise;
  sc.failure_switch = sim::cli::parse_switch_windows(o.failure_switch);
  sc.physics_rate_hz = o.physics_rate_hz;
  if (o.launch == "air") {
    sc.launch = sim::sitl::LaunchMode::InAir;
  } else if (o.launch != "catapult") {
    throw sim::cli::CommandError{2, "--launch '" + o.launch + "': expected catapult or air"};
  }
  if (o.autopilot != "app" && o.autopilot != "basic")
    throw sim::cli::CommandError{2, "--autopilot '" + o.autopilot + "': expected app or basic"};
  const StateChoice state = state_for(o);
  sc.state_source = state.source;

  // A user table (e.g. `fwsim failure fit --table-out`), read before anything is written.
  std::optional<fc::FailureTable> table;
  if (!o.failure_table.empty()) {
    if (o.autopilot != "app")
      throw sim::cli::CommandError{
          2, "--failure-table: only the flight application (--autopilot app) flies failures"};
    try {
      table = sim::load_failure_table_file(o.failure_table).table;
    } catch (const sim::FailureInputError& e) {
      throw sim::cli::CommandError{2, std::string("--failure-table: ") + e.what()};
    }
  }

  std::unique_ptr<sim::sitl::CsvLogWriter> log;
  if (!o.log.empty()) {
    try {
      log = std::make_unique<sim::sitl::CsvLogWriter>(o.log);
    } catch (const std::runtime_error& e) {
      throw sim::cli::CommandError{2, std::string("--log: ") + e.what()};
    }
  }
  std::unique_ptr<sim::sitl::Autopilot> autopilot;
  const sim::sitl::FlightAppAutopilot* app = nullptr;  ///< the flight application, if it flies
  if (o.autopilot == "app") {
    // The firmware's flight application with PX4 v1.10 defaults, the SITL overrides, then the
    // user's.
    fc::ParamStore params{fw::kParamTable};
    params.set_all(sim::sitl::sitl_param_overrides());  // the table's own values: cannot fail
    sim::cli::apply_overrides(params, o.params);
    sc.failure_switch_channel = static_cast<std::size_t>(params.get_int("FW_AF_RC_CHAN"));
    try {
      auto owned = std::make_unique<sim::sitl::FlightAppAutopilot>(params, mission,
                                                                   table ? &*table : nullptr);
      owned->app().load_geofence(fence);
      app = owned.get();
      autopilot = std::move(owned);
    } catch (const std::invalid_argument& e) {
      throw sim::cli::CommandError{2, std::string("--plan/--param: ") + e.what()};
    }
    sc.servo_pwm = app->app().config().pwm;  // the board's PWM stage with the flight's PWM_AUX_*
  } else {
    if (!o.params.empty())
      throw sim::cli::CommandError{
          2, "--param: only the flight application (--autopilot app) has parameters"};
    auto basic = std::make_unique<sim::sitl::BasicAutopilot>(mission);
    if (sc.launch == sim::sitl::LaunchMode::InAir) basic->start_airborne();
    autopilot = std::move(basic);
  }
  sim::sitl::FlightSummary s;
  std::optional<fc::EkfStatus> estimator;
  std::vector<std::uint64_t> breach_us;  ///< when each geofence breach began
  try {
    sim::sitl::SitlRunner runner(sc, airframe, *autopilot, mission, log.get());
    while (runner.step()) {
      if (app != nullptr && app->app().status().geofence_breaches != breach_us.size())
        breach_us.push_back(app->app().status().geofence_breach_us);
    }
    s = runner.summary();
    if (app != nullptr && sc.state_source == sim::sitl::StateSource::Estimate)
      estimator = app->app().estimator().status();
    if (log) log->close();
  } catch (const std::invalid_argument& e) {
    throw sim::cli::CommandError{2, e.what()};
  } catch (const sim::io::OutputError& e) {
    throw sim::cli::CommandError{1, std::string("--log: ") + e.what()};
  }
  fmt::print("flight: seed {} plan {} airframe {} autopilot {} state {}{}\n", o.seed, o.plan,
             airframe.name, o.autopilot, state.name,
             state.why.empty() ? std::string() : " (" + state.why + ")");
  if (table) {
    fmt::print("  failure table:     {} ({} states, fnv1a64 {:016x}; FW_AF_TABLE unused)\n",
               o.failure_table, table->size(), sim::failure_table_fnv1a64(*table));
  }
  fmt::print("  end:               {}\n", sim::sitl::to_string(s.end));
  fmt::print("  duration:          {:.1f} s\n", s.duration_s);
  fmt::print("  distance:          {:.1f} m\n", s.distance_m);
  fmt::print("  max cross-track:   {:.1f} m\n", s.max_cross_track_m);
  fmt::print("  max altitude:      {:.1f} m\n", s.max_alt_m);
  fmt::print("  mission:           at item index {} of {} items{}\n", s.mission_index,
             mission.size(), s.mission_finished ? " (finished)" : "");
  fmt::print("  crash:             {}\n", s.crashed ? "yes" : "no");
  if (s.end == sim::sitl::FlightEnd::Touchdown || s.end == sim::sitl::FlightEnd::Crash) {
    fmt::print(
        "  ground contact:    {:.1f} m/s over the ground, sinking {:.2f} m/s, bank {:.1f} deg\n",
        s.contact_ground_speed_m_s, s.contact_sink_m_s, s.contact_bank_deg);
  }
  fmt::print(
      "  geofence:          {} areas ({} polygons, {} circles; {} fence items), {} rally "
      "points (kept, not flown: RTL_TYPE 1 returns home)\n",
      fence.area_count(), fence.polygon_count(), fence.circle_count(), fence.item_count(),
      rally.count());
  if (app != nullptr) {
    const fc::GeofenceConfig& g = app->app().config().geofence;
    fmt::print("  geofence breaches: {} (GF_ACTION {}{})", breach_us.size(),
               static_cast<int>(g.action),
               g.action == fc::GeofenceAction::None ? ", not checked" : "");
    for (std::size_t k = 0; k < breach_us.size() && k < 10; ++k)
      fmt::print("{} {:.1f} s", k == 0 ? " at" : ",", static_cast<double>(breach_us[k]) * 1e-6);
    fmt::print("{}\n", breach_us.size() > 10 ? ", ..." : "");
  } else {
    fmt::print("  geofence breaches: not checked (the basic autopilot has no geofence)\n");
  }
  fmt::print("  physics faults:    {}\n", s.faults);
  if (estimator) {
    const fc::EkfStatus& e = *estimator;
    fmt::print(
        "  estimator:         fused/rejected gps vel {}/{} pos {}/{}, baro {}/{}, mag {}/{}, "
        "airspeed {}/{}; non-finite {}; resets {} (vel {}, pos {}, hgt {})\n",
        e.gps_vel.fused, e.gps_vel.rejected, e.gps_pos.fused, e.gps_pos.rejected, e.baro.fused,
        e.baro.rejected, e.mag.fused, e.mag.rejected, e.airspeed.fused, e.airspeed.rejected,
        e.imu.non_finite + e.gps_pos.non_finite + e.baro.non_finite + e.mag.non_finite +
            e.airspeed.non_finite,
        e.filter_reset_count, e.vel_reset_count, e.pos_reset_count, e.hgt_reset_count);
  }
  if (log) fmt::print("  log:               {} ({} rows)\n", o.log, log->rows());
  if (s.end == sim::sitl::FlightEnd::Fault)
    throw sim::cli::CommandError{3, "flight ended on a physics fault"};
}

const sim::cli::CommandRegistrar kFly{sim::cli::Command{
    "fly", "Fly one SITL mission with a seed; write a CSV log and print a summary",
    [](CLI::App& sub) {
      auto o = std::make_shared<FlyOptions>();
      sub.add_option("--seed", o->seed, "seed of wind, turbulence and sensor noise, >= 0");
      sub.add_option("--plan", o->plan,
                     "hilbert | rect | rect10 | square | line | FILE.plan (QGroundControl)")
          ->capture_default_str();
      sub.add_option("--autopilot", o->autopilot,
                     "app (the firmware's flight application) | basic (sim reference)")
          ->capture_default_str();
      sub.add_option("--param", o->params, "flight application parameter NAME=VALUE (repeatable)");
      sub.add_option("--log", o->log, "CSV log file to write");
      sub.add_option("--duration", o->duration_s, "longest flight, s")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--wind", o->wind,
                     fmt::format("steady wind N E D, m/s (air velocity; speed at most {:g})",
                                 sim::sitl::kMaxWind_m_s))
          ->expected(3);
      sub.add_option(
          "--turbulence", o->turbulence,
          fmt::format("Dryden W20, m/s, 0 .. {:g} (0 = none)", sim::sitl::kMaxTurbulenceW20_m_s));
      sub.add_flag("--no-noise", o->no_noise, "sensors report the exact truth");
      sub.add_option("--state", o->state,
                     "what the controllers fly on: estimate (the default: the onboard estimator "
                     "on the sensor samples) | truth (for comparison; the default with --launch "
                     "air or --autopilot basic, which cannot fly on the estimate)");
      sub.add_option("--failure-switch", o->failure_switch,
                     "failure switch (RC channel FW_AF_RC_CHAN) on between ON_S:OFF_S, seconds "
                     "(repeatable)");
      sub.add_option("--failure-table", o->failure_table,
                     "failure table file to fly instead of FW_AF_TABLE's (JSON, e.g. from "
                     "`fwsim failure fit --table-out`)");
      sub.add_option("--launch", o->launch, "catapult | air")->capture_default_str();
      sub.add_option("--airframe", o->airframe,
                     "airframe JSON file (default: built-in PX4 v1.10 plane)");
      sub.add_option("--physics-rate", o->physics_rate_hz, "physics steps per second")
          ->capture_default_str();
      sub.callback([o] { run_fly(*o); });
    }}};

}  // namespace
