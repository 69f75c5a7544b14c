// SPDX-License-Identifier: MIT
#include "sim/sitl/flight_app_autopilot.hpp"

#include <stdexcept>
#include <string>

#include "firmware/hil/hil_params.hpp"
#include "shared/failsafe/failsafe_types.hpp"
#include "sim/sitl/estimator_feed.hpp"

namespace sim::sitl {

// One table for SITL and the HIL images, so both fly the same application.
std::span<const fc::ParamAssignment> sitl_param_overrides() {
  return fw::kHilParamOverrides;
}

FlightAppAutopilot::FlightAppAutopilot(const fc::ParamStore& params,
                                       std::span<const fc::MissionItem> mission,
                                       const fc::FailureTable* failure_table)
    : mission_(mission.begin(), mission.end()) {
  fw::AppConfigResult cfg = fw::load_app_config(params);
  if (!cfg.ok()) {
    throw std::invalid_argument("parameter " + std::string(cfg.param) + ": " +
                                std::string(cfg.reason));
  }
  cfg.config.failure_table = failure_table;  // FlightApp copies it
  // What an integrator sets for this simulator's sensors (their delays and earth field do not
  // depend on the scenario).
  cfg.config.estimator = ekf_config_for(SensorSuite::Config{});
  app_ = std::make_unique<fw::FlightApp>(cfg.config);
  if (const fw::ConfigCheck& c = app_->config_check(); !c.ok()) {
    throw std::invalid_argument(
        !c.failure.ok() && c.failure.error != fc::FailureTableError::Unreachable
            ? "the failure table: " + std::string(fc::to_string(c.failure.error)) + " (state " +
                  std::to_string(c.failure.state) + ")"
        : c.rcac != fc::RcacConfigError::None
            ? "RCAC channel " + std::to_string(static_cast<unsigned>(c.rcac_axis)) + ": " +
                  fc::to_string(c.rcac)
            : "the estimator's configuration: " + std::string(fc::to_string(c.estimator)));
  }
  const fc::MissionCheck check = app_->load_mission(mission_);
  if (!check.ok()) {
    throw std::invalid_argument("mission item " + std::to_string(check.index) + ": " +
                                std::string(fc::mission_check_reason(mission_, check)));
  }
}

fc::ActuatorCommands FlightAppAutopilot::tick(std::uint64_t now_us, const fc::VehicleState& state,
                                              const hal::RcFrame& rc) {
  return app_->tick(now_us, state, rc);
}

fc::ActuatorCommands FlightAppAutopilot::tick(std::uint64_t now_us, fw::SensorInput& sensors,
                                              const hal::RcFrame& rc) {
  return app_->tick(now_us, sensors, rc);
}

AutopilotStatus FlightAppAutopilot::status() const {
  const fw::FlightStatus& s = app_->status();
  const fc::PositionControlStatus p = app_->position_status();
  return AutopilotStatus{p.mission_index, p.mission_finished, s.failure_mask,
                         fc::safe_outputs(s.nav_state)};
}

}  // namespace sim::sitl
