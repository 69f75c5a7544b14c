// SPDX-License-Identifier: MIT
#pragma once
#include <string>

#include "sim/experiment/flight_runner.hpp"

namespace sim::experiment {

/// The mission named by ExperimentDesign::plan: "hilbert" (orders 1-4 in four quadrants, the
/// shared/plan defaults), a built-in SITL mission ("rect", "square", "line"), or a QGroundControl
/// .plan file. Throws std::invalid_argument naming the plan and the problem (unreadable file,
/// item and field of a malformed plan).
ExperimentPlan load_experiment_plan(const std::string& plan);

}  // namespace sim::experiment
