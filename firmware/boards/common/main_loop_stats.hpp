// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fw {

/// What a run of the board's main loop (fw::run_main_loop) did.
struct MainLoopStats {
  std::uint64_t loops = 0;      ///< periods run (with or without a state)
  std::uint64_t hil_steps = 0;  ///< periods that ticked the app on a new state
  std::uint64_t overruns = 0;   ///< periods whose work ended after their deadline
  /// worst period's work, in cycle-counter units (cycles, or QEMU instructions)
  std::uint32_t max_cost = 0;
  std::uint64_t telemetry_bytes = 0;  ///< bytes the parser saw
  bool shutdown = false;              ///< ended by the simulator's shutdown command
  bool config_error = false;          ///< the parameters did not make a configuration: nothing ran
};

}  // namespace fw
