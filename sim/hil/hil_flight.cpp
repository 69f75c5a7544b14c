// SPDX-License-Identifier: MIT
#include "sim/hil/hil_flight.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "firmware/app/app_config.hpp"
#include "firmware/app/param_table.hpp"
#include "firmware/hil/hil_mission.hpp"
#include "firmware/hil/hil_params.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace sim::hil {
namespace {

/// FlightAppAutopilot that also records the failure events, in the firmware's report format.
class RecordingAutopilot final : public sitl::SensorAutopilot {
 public:
  RecordingAutopilot(const fc::ParamStore& params, std::vector<ReportedFailure>& out)
      : inner_(params, fw::kHilMission), out_(out) {}
  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                            const hal::RcFrame& rc) override {
    return record(inner_.tick(now_us, state, rc));
  }
  fc::ActuatorCommands tick(std::uint64_t now_us, fw::SensorInput& sensors,
                            const hal::RcFrame& rc) override {
    return record(inner_.tick(now_us, sensors, rc));
  }
  sitl::AutopilotStatus status() const override { return inner_.status(); }

 private:
  fc::ActuatorCommands record(const fc::ActuatorCommands& c) {
    if (const auto& e = inner_.app().status().failure_event) {
      out_.push_back({e->transition.time_us / 1000U, e->transition.from, e->transition.to,
                      e->transition.mask});
    }
    return c;
  }

  sitl::FlightAppAutopilot inner_;
  std::vector<ReportedFailure>& out_;
};

void run(sitl::SitlRunner& runner, RecordedFlight& r, const HilEndpoint* endpoint) {
  r.track.push_back({runner.now_us(), runner.truth().pos_ned});
  while (runner.step()) {
    r.track.push_back({runner.now_us(), runner.truth().pos_ned});
    if (endpoint != nullptr && endpoint->link_lost()) {
      r.link_lost = true;
      break;
    }
  }
  if (runner.ended()) r.track.push_back({runner.now_us(), runner.truth().pos_ned});
  r.summary = runner.summary();
}

}  // namespace

std::size_t hil_failure_switch_channel() {
  fc::ParamStore params{fw::kParamTable};
  params.set_all(fw::kHilParamOverrides);
  const fw::AppConfigResult cfg = fw::load_app_config(params);
  if (!cfg.ok()) {
    throw std::invalid_argument("the HIL parameters make no configuration: " +
                                std::string(cfg.param) + " " + std::string(cfg.reason));
  }
  return cfg.config.failure.rc_channel;
}

RecordedFlight fly_in_process(const sitl::Scenario& scenario, const Airframe& airframe,
                              HilInputMode input, sitl::CsvLogWriter* log) {
  fc::ParamStore params{fw::kParamTable};
  params.set_all(fw::kHilParamOverrides);
  RecordedFlight r;
  RecordingAutopilot ap(params, r.failures);
  sitl::Scenario sc = scenario;
  sc.state_source =
      input == HilInputMode::Sensors ? sitl::StateSource::Estimate : sitl::StateSource::Truth;
  sitl::SitlRunner runner(sc, airframe, ap, fw::kHilMission, log);
  run(runner, r, nullptr);
  return r;
}

RecordedFlight fly_hil(HilEndpoint& endpoint, const sitl::Scenario& scenario,
                       const Airframe& airframe, sitl::CsvLogWriter* log, bool shutdown_at_end) {
  RecordedFlight r;
  sitl::SitlRunner runner(scenario, airframe, endpoint, fw::kHilMission, log);
  endpoint.attach_sensors(&runner.sensors());
  run(runner, r, &endpoint);
  if (shutdown_at_end) endpoint.shutdown();
  r.failures = endpoint.failures();
  r.link = endpoint.stats();
  return r;
}

FlightComparison compare_flights(const RecordedFlight& a, const RecordedFlight& b) {
  FlightComparison c;
  c.failures_a = a.failures.size();
  c.failures_b = b.failures.size();
  c.timeline_equal = a.failures == b.failures;
  if (!c.timeline_equal) {
    const auto [ia, ib] =
        std::mismatch(a.failures.begin(), a.failures.end(), b.failures.begin(), b.failures.end());
    c.first_timeline_difference = static_cast<std::size_t>(ia - a.failures.begin());
    (void)ib;
  }
  c.length_a = a.track.size();
  c.length_b = b.track.size();
  // Both tracks are sampled on the same integer clock: match points by time stamp.
  std::size_t j = 0;
  double sum = 0.0;
  for (const TrackPoint& p : a.track) {
    while (j < b.track.size() && b.track[j].time_us < p.time_us) ++j;
    if (j >= b.track.size()) break;
    if (b.track[j].time_us != p.time_us) continue;
    const double d = (p.pos_ned - b.track[j].pos_ned).norm();
    c.max_track_error_m = std::max(c.max_track_error_m, d);
    sum += d;
    ++c.compared_points;
  }
  if (c.compared_points > 0) c.mean_track_error_m = sum / static_cast<double>(c.compared_points);
  return c;
}

std::string FlightComparison::describe() const {
  std::string s = fmt::format("failure timeline: {} ({} vs {} events",
                              timeline_equal ? "identical" : "DIFFERENT", failures_a, failures_b);
  if (!timeline_equal)
    s += fmt::format(", first difference at event {}", first_timeline_difference);
  s += fmt::format(
      ")\ntrack: max error {:.3f} m, mean {:.3f} m over {} common points (lengths {} and {})",
      max_track_error_m, mean_track_error_m, compared_points, length_a, length_b);
  return s;
}

}  // namespace sim::hil
