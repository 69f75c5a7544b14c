// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_plan.hpp"

#include <stdexcept>
#include <utility>

#include "shared/plan/hilbert_mission.hpp"
#include "sim/dtw/track_comparison.hpp"
#include "sim/plan/qgc_plan.hpp"
#include "sim/sitl/missions.hpp"

namespace sim::experiment {

ExperimentPlan load_experiment_plan(const std::string& plan) {
  ExperimentPlan p;
  if (plan == "hilbert") {
    p.mission.resize(fc::kHilbertMissionSize);
    const fc::HilbertMissionResult r =
        fc::build_hilbert_mission(fc::HilbertPlanConfig{}, p.mission);
    if (r.error != fc::HilbertPlanError::None) {
      throw std::invalid_argument("plan 'hilbert': " + std::string(fc::to_string(r.error)));
    }
    p.mission.resize(r.count);
  } else if (std::vector<fc::MissionItem> m = sitl::mission_by_name(plan); !m.empty()) {
    p.mission = std::move(m);
  } else {
    try {
      LocalPlan local = read_plan_file(plan);
      p.mission = std::move(local.items);
      p.home = local.home;
    } catch (const PlanFileError& e) {
      throw std::invalid_argument(std::string("plan: ") + e.what());
    }
    if (p.mission.empty()) throw std::invalid_argument("plan '" + plan + "': no mission items");
  }
  p.polyline = mission_polyline(p.mission);
  return p;
}

}  // namespace sim::experiment
