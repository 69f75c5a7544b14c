// SPDX-License-Identifier: MIT
#pragma once
#include <string>

#include "sim/experiment/experiment_design.hpp"
#include "sim/experiment/flight_runner.hpp"

namespace sim::experiment {

/// The mission named by ExperimentDesign::plan: "hilbert" (orders 1-4 in four quadrants, the
/// shared/plan defaults), a built-in SITL mission ("rect", "square", "line"), or a QGroundControl
/// .plan file. Throws std::invalid_argument naming the plan and the problem (unreadable file,
/// item and field of a malformed plan).
/// `check`: a .plan file's flight check (PlanCheck); the built-in missions are checked by the
/// flight (and by check_experiment_plan).
ExperimentPlan load_experiment_plan(const std::string& plan, PlanCheck check = PlanCheck::Defaults);

/// The plan's mission checked as each flight of the design will load it (fc::check_mission with
/// the mission settings of every controller configuration in every condition, so a condition's
/// FW_LND_* decide its landings): empty, or a message naming the condition, the controller, the
/// item and the reason. Assumes validate(d) passed.
std::string check_experiment_plan(const ExperimentDesign& d, const ExperimentPlan& plan);

}  // namespace sim::experiment
