// SPDX-License-Identifier: MIT
#include "sim/experiment/experiment_plan.hpp"

#include <fmt/core.h>

#include <stdexcept>
#include <utility>

#include "firmware/app/app_config.hpp"
#include "firmware/app/param_table.hpp"
#include "shared/plan/hilbert_mission.hpp"
#include "sim/dtw/track_comparison.hpp"
#include "sim/plan/qgc_plan.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/missions.hpp"

namespace sim::experiment {

ExperimentPlan load_experiment_plan(const std::string& plan, PlanCheck check) {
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
      LocalPlan local = read_plan_file(plan, check);
      p.mission = std::move(local.items);
      p.home = local.home;
      p.fence = local.fence;
      p.rally = local.rally;
    } catch (const PlanFileError& e) {
      throw std::invalid_argument(std::string("plan: ") + e.what());
    }
    if (p.mission.empty()) throw std::invalid_argument("plan '" + plan + "': no mission items");
  }
  p.polyline = mission_polyline(p.mission);
  return p;
}

std::string check_experiment_plan(const ExperimentDesign& d, const ExperimentPlan& plan) {
  for (const ResolvedController& c : resolve_controllers(d)) {
    for (std::size_t k = 0; k < d.conditions.size(); ++k) {
      fc::ParamStore store{fw::kParamTable};
      store.set_all(sitl::sitl_param_overrides());
      for (const auto& [name, value] : flight_params(d, c, k))
        store.set(name, static_cast<float>(value));
      const fw::AppConfigResult cfg = fw::load_app_config(store);
      if (!cfg.ok()) continue;  // validate() reports it
      const fc::MissionCheck check = fc::check_mission(plan.mission, cfg.config.position.mission);
      if (!check.ok()) {
        return fmt::format("condition '{}', controller '{}': {}", d.conditions[k].name, c.name,
                           mission_check_message(plan.mission, check));
      }
    }
  }
  return {};
}

}  // namespace sim::experiment
