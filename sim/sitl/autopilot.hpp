// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/app/sensor_input.hpp"
#include "hal/rc_input.hpp"
#include "shared/core/actuator.hpp"
#include "shared/core/vehicle_state.hpp"

namespace sim::sitl {

/// What the runner needs to know of the flight application, whichever one flies.
struct AutopilotStatus {
  std::size_t mission_index = 0;  ///< item being flown to
  bool mission_finished = false;
  std::uint8_t failure_mask = 0;  ///< failed actuators (fc::bit_of)
  /// What flies wants the outputs at their disarmed values (fc::safe_outputs: lockdown,
  /// termination): a PWM stage outputs its disarmed pulses.
  bool outputs_safe = false;
};

/// The flight application as the lock-step runner sees it: one call per control tick, on the
/// true state. The firmware's fw::FlightApp is wrapped by FlightAppAutopilot (a SensorAutopilot);
/// BasicAutopilot is the sim's own small reference controller for physics tests (truth only).
class Autopilot {
 public:
  virtual ~Autopilot() = default;
  virtual fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                                    const hal::RcFrame& rc) = 0;
  virtual AutopilotStatus status() const = 0;
};

/// An autopilot with its own estimator: it also flies on the sensor samples
/// (Scenario::state_source Estimate), and must say how. The runner flies an Estimate scenario
/// only with one of these.
class SensorAutopilot : public Autopilot {
 public:
  using Autopilot::tick;
  /// Called instead of the state tick when the scenario's state source is Estimate. `sensors` is
  /// the drivers' buffer of this tick: the autopilot may attack it in place (fw::FlightApp's
  /// sensor injector does), so the runner gives every tick a new one and logs its own samples.
  virtual fc::ActuatorCommands tick(std::uint64_t now_us, fw::SensorInput& sensors,
                                    const hal::RcFrame& rc) = 0;
};

}  // namespace sim::sitl
