// SPDX-License-Identifier: MIT
#pragma once
// Helpers shared by the closed-loop scenario tests: the firmware's flight application with the
// SITL parameter overrides, and an "autopilot" that holds fixed commands (open loop).
#include <memory>
#include <span>
#include <vector>

#include "firmware/app/param_table.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace scenario {

/// `in_air`: the flight starts in the air, so launch detection is switched off (LAUN_ALL_ON 0).
inline std::unique_ptr<sim::sitl::FlightAppAutopilot> flight_app(
    std::span<const fc::MissionItem> mission, bool in_air = false) {
  fc::ParamStore params{fw::kParamTable};
  params.set_all(sim::sitl::sitl_param_overrides());
  if (in_air) params.set("LAUN_ALL_ON", 0.0F);
  return std::make_unique<sim::sitl::FlightAppAutopilot>(params, mission);
}

/// Open loop: the same actuator commands every tick.
class FixedCommands final : public sim::sitl::Autopilot {
 public:
  explicit FixedCommands(const fc::ActuatorCommands& c) : c_(c) {}
  fc::ActuatorCommands tick(std::uint64_t, const fc::VehicleState&, const hal::RcFrame&) override {
    return c_;
  }
  sim::sitl::AutopilotStatus status() const override { return {}; }

 private:
  fc::ActuatorCommands c_;
};

/// Placed in the air, trimmed, noise off. On the true state: the estimator aligns on the ground
/// (the runner refuses an in-air start on the estimate).
inline sim::sitl::Scenario in_air(double alt_m, double speed_m_s) {
  sim::sitl::Scenario sc;
  sc.state_source = sim::sitl::StateSource::Truth;
  sc.launch = sim::sitl::LaunchMode::InAir;
  sc.in_air_alt_m = alt_m;
  sc.in_air_speed_m_s = speed_m_s;
  sc.in_air_throttle = 0.27;
  sc.sensor_noise = false;
  sc.stop_when_mission_finished = false;
  return sc;
}

inline double roll_of(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return std::atan2(r(2, 1), r(2, 2));
}

}  // namespace scenario
