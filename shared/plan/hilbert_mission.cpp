// SPDX-License-Identifier: MIT
#include "shared/plan/hilbert_mission.hpp"

#include <cmath>

#include "shared/params/param_store.hpp"

namespace fc {
namespace {

constexpr float kGravity = 9.80665F;  // m/s^2
constexpr float kPi = 3.14159265358979F;

bool in_bounds(float v, const ParamDef& def) {
  return std::isfinite(v) && v >= def.min && v <= def.max;
}

/// The recursion's placement of sub-curve `quadrant` (0..3) in [-1, 1]^2 (see hilbert_curve.hpp).
PlanPoint place(int quadrant, PlanPoint p) {
  switch (quadrant) {
    case 0:
      return {0.5F * (p.y - 1.0F), 0.5F * (p.x - 1.0F)};  // (w - a)/2, south-west
    case 1:
      return {0.5F * (p.x - 1.0F), 0.5F * (p.y + 1.0F)};  // (z - b)/2, north-west
    case 2:
      return {0.5F * (p.x + 1.0F), 0.5F * (p.y + 1.0F)};  // (z + a)/2, north-east
    default:
      return {0.5F * (1.0F - p.y), 0.5F * (-1.0F - p.x)};  // (b - w)/2, south-east
  }
}

}  // namespace

std::string_view to_string(HilbertPlanError e) {
  switch (e) {
    case HilbertPlanError::None:
      return "ok";
    case HilbertPlanError::FieldSize:
      return "PLN_FIELD_SIZE: not finite or out of range [100, 100000] m";
    case HilbertPlanError::Altitude:
      return "PLN_ALT: not finite or out of range [5, 1000] m";
    case HilbertPlanError::CruiseSpeed:
      return "PLN_SPEED: not finite or out of range [5, 40] m/s";
    case HilbertPlanError::LeadIn:
      return "PLN_LEAD_IN: not finite or out of range [0, 10000] m";
    case HilbertPlanError::BufferTooSmall:
      return "mission buffer smaller than kHilbertMissionSize";
  }
  return "unknown";
}

HilbertPlanConfig hilbert_plan_config(const ParamStore& params) {
  HilbertPlanConfig cfg;
  cfg.field_size_m = params.get("PLN_FIELD_SIZE");
  cfg.altitude_m = params.get("PLN_ALT");
  cfg.cruise_speed_m_s = params.get("PLN_SPEED");
  cfg.lead_in_m = params.get("PLN_LEAD_IN");
  return cfg;
}

HilbertPlanError validate(const HilbertPlanConfig& cfg) {
  if (!in_bounds(cfg.field_size_m, kHilbertPlanParams[0])) return HilbertPlanError::FieldSize;
  if (!in_bounds(cfg.altitude_m, kHilbertPlanParams[1])) return HilbertPlanError::Altitude;
  if (!in_bounds(cfg.cruise_speed_m_s, kHilbertPlanParams[2])) return HilbertPlanError::CruiseSpeed;
  if (!in_bounds(cfg.lead_in_m, kHilbertPlanParams[3])) return HilbertPlanError::LeadIn;
  return HilbertPlanError::None;
}

HilbertMissionResult build_hilbert_mission(const HilbertPlanConfig& cfg,
                                           std::span<MissionItem> out) {
  if (const HilbertPlanError e = validate(cfg); e != HilbertPlanError::None) return {e, 0};
  if (out.size() < kHilbertMissionSize) return {HilbertPlanError::BufferTooSmall, 0};

  const float half = 0.5F * cfg.field_size_m;
  const float centre_north = cfg.lead_in_m + half;
  std::size_t k = 0;

  MissionItem takeoff;
  takeoff.command = MissionCommand::Takeoff;
  takeoff.north_m = 0.5F * cfg.lead_in_m;  // straight ahead of the launch, short of the field
  takeoff.alt_m = cfg.altitude_m;
  out[k++] = takeoff;

  for (int q = 0; q < 4; ++q) {
    // 2 KiB of stack for the largest curve: no heap, and the caller's buffer stays
    // MissionItem-typed.
    const int order = kHilbertPlanOrders[static_cast<std::size_t>(q)];
    std::array<PlanPoint, hilbert_point_count(4)> curve{};
    const std::size_t n = hilbert_curve(order, curve);
    for (std::size_t j = 0; j < n; ++j) {
      const PlanPoint p = place(q, curve[j]);
      MissionItem wp;
      wp.command = MissionCommand::Waypoint;
      wp.east_m = half * p.x;
      wp.north_m = centre_north + half * p.y;
      wp.alt_m = cfg.altitude_m;
      out[k++] = wp;
    }
  }

  MissionItem rtl;
  rtl.command =
      MissionCommand::ReturnToLaunch;  // position and altitude unused (PX4: RTL_RETURN_ALT)
  out[k++] = rtl;
  return {HilbertPlanError::None, k};
}

Flyability check_flyable(const HilbertPlanConfig& cfg, const FlyabilityLimits& limits) {
  Flyability f;
  const float v = cfg.cruise_speed_m_s;
  f.order4_spacing_m = cfg.field_size_m / 32.0F;
  f.min_turn_radius_m = v * v / (kGravity * std::tan(limits.bank_limit_rad));
  // PX4 accepts a fixed-wing waypoint within max(NAV_ACC_RAD, min(500 m, L1 distance)).
  const float l1_distance = std::fmin(500.0F, limits.l1_damping * limits.l1_period_s / kPi * v);
  f.acceptance_radius_m = std::fmax(limits.nav_acc_rad_m, l1_distance);
  f.min_spacing_m = std::fmax(2.0F * f.min_turn_radius_m, f.acceptance_radius_m);
  f.ok = f.order4_spacing_m > f.min_spacing_m;
  return f;
}

}  // namespace fc
