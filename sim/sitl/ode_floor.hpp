// SPDX-License-Identifier: MIT
#pragma once
// The physics floor of `fwsim bench-sim`: what a bare program pays for ODE alone. One body with
// the airframe's mass and inertia, ODE's default world set-up, finite rotation and gyroscopic
// modes as the simulator uses them, dWorldStep at a fixed rate, and three force calls a step
// (two body-frame forces at points, one torque): more than the simulator itself now makes (one
// force and one torque a step), so the floor does not flatter the ratio.
#include <cstdint>

namespace sim::sitl {

struct OdeFloorResult {
  double simulated_s = 0.0;
  double cpu_s = 0.0;  ///< process CPU time of the stepping loop
  /// Body position at the end (so the work cannot be optimised away; also printed).
  double final_x_m = 0.0;
};

/// Steps the floor body `steps` times at `rate_hz`.
OdeFloorResult run_ode_floor(std::uint64_t steps, std::uint32_t rate_hz);

}  // namespace sim::sitl
