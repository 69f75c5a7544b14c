// SPDX-License-Identifier: MIT
// `fwsim plan write`: the default Hilbert mission as a QGroundControl .plan.
// `fwsim plan show`:  validate a .plan and print its items in the local frame of home.
#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "shared/plan/hilbert_mission.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/dtw/resample.hpp"
#include "sim/dtw/track_comparison.hpp"
#include "sim/plan/qgc_plan.hpp"

namespace {

struct WriteOptions {
  std::string output = "hilbert.plan";
  fc::HilbertPlanConfig cfg;
  sim::PlanHome home;
};

void write_plan(const WriteOptions& o) {
  std::vector<fc::MissionItem> items(fc::kHilbertMissionSize);
  const auto r = fc::build_hilbert_mission(o.cfg, items);
  if (r.error != fc::HilbertPlanError::None) {
    throw sim::cli::CommandError{2,
                                 std::string("plan write: ") + std::string(fc::to_string(r.error))};
  }
  items.resize(r.count);
  if (!std::isfinite(o.home.lat_deg) || std::fabs(o.home.lat_deg) > 89.0) {
    throw sim::cli::CommandError{2, "plan write: --home-lat must be in [-89, 89] deg"};
  }
  if (!std::isfinite(o.home.lon_deg) || std::fabs(o.home.lon_deg) > 180.0) {
    throw sim::cli::CommandError{2, "plan write: --home-lon must be in [-180, 180] deg"};
  }
  sim::LocalPlan plan;
  plan.home = o.home;
  plan.cruise_speed_m_s = static_cast<double>(o.cfg.cruise_speed_m_s);
  plan.items = std::move(items);
  try {
    sim::write_plan_file(o.output, plan);
  } catch (const sim::PlanFileError& e) {
    throw sim::cli::CommandError{2, std::string("plan write: ") + e.what()};
  }
  const fc::Flyability f = fc::check_flyable(o.cfg);
  const double length = sim::polyline_length(sim::mission_polyline(plan.items));
  fmt::print("wrote {} ({} items: takeoff, Hilbert orders 1-4, return)\n", o.output,
             plan.items.size());
  fmt::print("field {:.0f} m, altitude {:.0f} m, speed {:.1f} m/s; path {:.1f} km, ~{:.0f} min\n",
             o.cfg.field_size_m, o.cfg.altitude_m, o.cfg.cruise_speed_m_s, length / 1000.0,
             length / static_cast<double>(o.cfg.cruise_speed_m_s) / 60.0);
  fmt::print(
      "order-4 leg {:.1f} m vs needed {:.1f} m (2 x turn radius {:.1f} m, acceptance radius {:.1f} "
      "m): {}\n",
      f.order4_spacing_m, f.min_spacing_m, f.min_turn_radius_m, f.acceptance_radius_m,
      f.ok ? "flyable" : "TOO TIGHT for PX4 defaults");
}

void show_plan(const std::string& path) {
  sim::LocalPlan plan;
  try {
    plan = sim::read_plan_file(path);
  } catch (const sim::PlanFileError& e) {
    throw sim::cli::CommandError{2, e.what()};
  }
  fmt::print("{}: home {:.7f}, {:.7f}, {:.1f} m AMSL; cruise {:.1f} m/s; {} items\n", path,
             plan.home.lat_deg, plan.home.lon_deg, plan.home.alt_amsl_m, plan.cruise_speed_m_s,
             plan.items.size());
  fmt::print("{:>5} {:<22} {:>11} {:>11} {:>8}\n", "item", "command", "north (m)", "east (m)",
             "alt (m)");
  for (std::size_t k = 0; k < plan.items.size(); ++k) {
    const auto& it = plan.items[k];
    fmt::print("{:>5} {:<22} {:>11.2f} {:>11.2f} {:>8.1f}\n", k,
               sim::mission_command_name(it.command), it.north_m, it.east_m, it.alt_m);
  }
  fmt::print("path length {:.1f} m (home, items, return)\n",
             sim::polyline_length(sim::mission_polyline(plan.items)));
  const fc::Geofence& f = plan.fence;
  fmt::print("geofence: {} areas ({} polygons, {} circles; {} of {} fence items)\n", f.area_count(),
             f.polygon_count(), f.circle_count(), f.item_count(), fc::kMaxFenceItems);
  for (std::size_t k = 0; k < f.area_count(); ++k) {
    const fc::FenceArea& a = f.area(k);
    const fc::FenceVertex& c = f.vertex(a.first);
    if (a.shape == fc::FenceShape::Circle) {
      fmt::print("  {} circle: centre {:.2f}, {:.2f} m, radius {:.1f} m\n",
                 a.inclusion ? "inclusion" : "exclusion", c.north_m, c.east_m, a.radius_m);
    } else {
      fmt::print("  {} polygon: {} vertices, the first at {:.2f}, {:.2f} m\n",
                 a.inclusion ? "inclusion" : "exclusion", a.count, c.north_m, c.east_m);
    }
  }
  // Where the nominal path leaves the fence (GF_ACTION 1 warns there in flight).
  const auto nominal = sim::mission_polyline(plan.items);
  std::size_t outside = 0;
  for (const auto& p : nominal)
    outside += !f.contains(static_cast<float>(p.x), static_cast<float>(p.y));  // x north, y east
  fmt::print("  {} of {} path points (home, items) outside the fence\n", outside, nominal.size());
  fmt::print(
      "rally points: {} of {} (kept, not flown: PX4 v1.10's fixed-wing RTL_TYPE 1 returns "
      "home)\n",
      plan.rally.count(), fc::kMaxRallyPoints);
  for (std::size_t k = 0; k < plan.rally.count(); ++k) {
    const fc::RallyPoint& r = plan.rally.point(k);
    fmt::print("  {:>3} {:11.2f} {:11.2f} {:8.1f}\n", k, r.north_m, r.east_m, r.alt_m);
  }
}

const sim::cli::CommandRegistrar kPlan{sim::cli::Command{
    "plan", "Write the default Hilbert mission as a QGroundControl .plan, or show a .plan",
    [](CLI::App& sub) {
      sub.require_subcommand(1);
      auto w = std::make_shared<WriteOptions>();
      CLI::App* write =
          sub.add_subcommand("write", "Write the Hilbert mission (orders 1-4 in four quadrants)");
      write->add_option("-o,--output", w->output, "Output .plan file")->capture_default_str();
      write
          ->add_option("--field-size", w->cfg.field_size_m,
                       "Side of the square field, m (PLN_FIELD_SIZE)")
          ->capture_default_str();
      write->add_option("--altitude", w->cfg.altitude_m, "Altitude above home, m (PLN_ALT)")
          ->capture_default_str();
      write->add_option("--speed", w->cfg.cruise_speed_m_s, "Cruise speed, m/s (PLN_SPEED)")
          ->capture_default_str();
      write
          ->add_option("--lead-in", w->cfg.lead_in_m,
                       "Home to the field's south edge, m (PLN_LEAD_IN)")
          ->capture_default_str();
      write->add_option("--home-lat", w->home.lat_deg, "Home latitude, deg")->capture_default_str();
      write->add_option("--home-lon", w->home.lon_deg, "Home longitude, deg")
          ->capture_default_str();
      write->add_option("--home-alt", w->home.alt_amsl_m, "Home altitude AMSL, m")
          ->capture_default_str();
      write->callback([w] { write_plan(*w); });

      auto path = std::make_shared<std::string>();
      CLI::App* show =
          sub.add_subcommand("show", "Validate a .plan and print its items in metres from home");
      show->add_option("plan", *path, "The .plan file")->required();
      show->callback([path] { show_plan(*path); });
    }}};

}  // namespace
