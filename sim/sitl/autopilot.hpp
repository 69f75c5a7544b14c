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
/// true state or (Scenario::state_source Estimate, for an autopilot that estimates) on the
/// sensor samples. The firmware's fw::FlightApp is wrapped by FlightAppAutopilot; BasicAutopilot
/// is the sim's own small reference controller for physics tests (truth only).
class Autopilot {
 public:
  virtual ~Autopilot() = default;
  virtual fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                                    const hal::RcFrame& rc) = 0;
  /// Whether it flies on sensor samples with its own estimator (the sensor tick below).
  virtual bool takes_sensors() const { return false; }
  /// Called instead of the state tick when takes_sensors(); the default throws std::logic_error.
  virtual fc::ActuatorCommands tick(std::uint64_t now_us, const fw::SensorInput& sensors,
                                    const hal::RcFrame& rc);
  virtual AutopilotStatus status() const = 0;
};

}  // namespace sim::sitl
