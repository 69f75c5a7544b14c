// SPDX-License-Identifier: MIT
#pragma once
#include <memory>
#include <span>
#include <vector>

#include "firmware/app/flight_app.hpp"
#include "shared/params/param_store.hpp"
#include "sim/sitl/autopilot.hpp"

namespace sim::sitl {

/// Parameter changes the default SITL airframe (sim/airframes/px4_v1.10_plane.json) flies with:
/// catapult launch detection on (the scenario's catapult), and the cruise throttle this airframe
/// needs at FW_AIRSPD_TRIM (0.27 at 15 m/s, from its drag polar; v1.10's default 0.6 is for a
/// heavier plane).
std::span<const fc::ParamAssignment> sitl_param_overrides();

/// The firmware's flight application (fw::FlightApp, the same task graph as on the boards), run
/// in-process by the lock-step runner.
class FlightAppAutopilot final : public SensorAutopilot {
 public:
  /// Reads the configuration from `params` (the estimator's: ekf_config_for() the simulator's
  /// sensors) and loads `mission`; a `failure_table` (copied) is
  /// flown instead of the one FW_AF_TABLE builds. Throws std::invalid_argument naming the
  /// parameter, the table or the mission item that is wrong.
  FlightAppAutopilot(const fc::ParamStore& params, std::span<const fc::MissionItem> mission,
                     const fc::FailureTable* failure_table = nullptr);

  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                            const hal::RcFrame& rc) override;
  fc::ActuatorCommands tick(std::uint64_t now_us, fw::SensorInput& sensors,
                            const hal::RcFrame& rc) override;
  AutopilotStatus status() const override;
  const fw::FlightApp& app() const { return *app_; }
  /// For scenarios that replay a failure timeline (FlightApp::set_failure_replay).
  fw::FlightApp& app() { return *app_; }

 private:
  std::vector<fc::MissionItem> mission_;  ///< the app keeps a span into this
  std::unique_ptr<fw::FlightApp> app_;
};

}  // namespace sim::sitl
