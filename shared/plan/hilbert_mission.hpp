// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "shared/core/mission_item.hpp"
#include "shared/params/param_def.hpp"
#include "shared/plan/hilbert_curve.hpp"

namespace fc {

class ParamStore;

// The paper's test pattern: Hilbert curves of orders 1, 2, 3 and 4 in the four quadrants of a
// square field, joined into one mission: TAKEOFF, the 4 + 16 + 64 + 256 curve vertices,
// RETURN_TO_LAUNCH.
//
// Layout (local frame of home: north up, east right). The field is the square
// east in [-F/2, F/2], north in [D, D + F] (F = field size, D = lead-in from home to its south
// edge). The quadrants hold the curves the way the order-(n+1) recursion places its four
// sub-curves, so the end of one is next to the start of the next and the mission is one continuous
// sweep:
//   order 1 south-west (mirrored about the diagonal), order 2 north-west, order 3 north-east,
//   order 4 south-east (mirrored about the anti-diagonal).
// It starts at the south-west corner and ends at the south-east corner, both near home.
//
// Why the default field is 2560 m (the order-4 quadrant sets the tightest turn):
//   A quadrant is F/2 wide, so order n has a waypoint spacing s_n = F / 2^(n+1); order 4: s4 =
//   F/32. A Hilbert curve's tightest manoeuvre is a U-turn: two 90 deg turns one leg (s) apart.
//   1. Turn radius at the bank limit, PX4 v1.10 defaults FW_R_LIM = 50 deg and trim airspeed 15
//   m/s:
//        R = V^2 / (g tan(phi)) = 225 / (9.81 * 1.192) = 19.3 m; a U-turn of width s needs s >= 2R
//        = 38.5 m.
//   2. Waypoint acceptance in PX4 fixed-wing missions is max(NAV_ACC_RAD = 10 m, L1 distance), with
//        L1 = FW_L1_DAMPING * FW_L1_PERIOD / pi * V = 0.75 * 20 / pi * 15 = 71.6 m.
//      If s were shorter than that, the aircraft would accept a waypoint as soon as it turned onto
//      the leg towards it and skip legs; so s must exceed 71.6 m.
//   The binding constraint is 2: s4 = 80 m (12% margin), F = 32 * 80 = 2560 m. Orders 1..3 then
//   have 640, 320 and 160 m legs. The nominal path is about 38 km (~42 min at 15 m/s). Altitude 50
//   m above home leaves room for the height lost to failures; lead-in 200 m lets the launch climb
//   finish before the field. check_flyable() repeats the derivation for any config.

/// Plan parameters (not PX4's; PLN_ prefix). PLN_SPEED is written to .plan files as cruiseSpeed.
inline constexpr std::array<ParamDef, 4> kHilbertPlanParams{{
    {"PLN_FIELD_SIZE", ParamType::Float, 2560.0F, 100.0F, 100000.0F, "m",
     "Side of the square field holding the four Hilbert quadrants"},
    {"PLN_ALT", ParamType::Float, 50.0F, 5.0F, 1000.0F, "m", "Mission altitude above home"},
    {"PLN_SPEED", ParamType::Float, 15.0F, 5.0F, 40.0F, "m/s", "Planned cruise airspeed"},
    {"PLN_LEAD_IN", ParamType::Float, 200.0F, 0.0F, 10000.0F, "m",
     "Distance from home to the field's south edge"},
}};
static_assert(param_table_valid(kHilbertPlanParams));

struct HilbertPlanConfig {
  float field_size_m = 2560.0F;    ///< side of the square field, m
  float altitude_m = 50.0F;        ///< above home, m
  float cruise_speed_m_s = 15.0F;  ///< planned airspeed, m/s
  float lead_in_m = 200.0F;        ///< home to the field's south edge, m
};

enum class HilbertPlanError : std::uint8_t {
  None,
  FieldSize,    ///< not finite or outside PLN_FIELD_SIZE bounds
  Altitude,     ///< not finite or outside PLN_ALT bounds
  CruiseSpeed,  ///< not finite or outside PLN_SPEED bounds
  LeadIn,       ///< not finite or outside PLN_LEAD_IN bounds
  BufferTooSmall,
};

std::string_view to_string(HilbertPlanError e);

/// The config held by a parameter store whose table includes kHilbertPlanParams.
HilbertPlanConfig hilbert_plan_config(const ParamStore& params);

/// Checks every field against the bounds of kHilbertPlanParams.
HilbertPlanError validate(const HilbertPlanConfig& cfg);

/// Orders flown, one per quadrant, in flight order.
inline constexpr std::array<int, 4> kHilbertPlanOrders{1, 2, 3, 4};

/// Items of the mission: TAKEOFF, 4 + 16 + 64 + 256 waypoints, RETURN_TO_LAUNCH = 342.
inline constexpr std::size_t kHilbertMissionSize = 2 + hilbert_point_count(1) +
                                                   hilbert_point_count(2) + hilbert_point_count(3) +
                                                   hilbert_point_count(4);

/// Writes the mission into `out` (at least kHilbertMissionSize items). `count` is the number
/// written.
struct HilbertMissionResult {
  HilbertPlanError error = HilbertPlanError::None;
  std::size_t count = 0;
};
HilbertMissionResult build_hilbert_mission(const HilbertPlanConfig& cfg,
                                           std::span<MissionItem> out);

/// The flyability argument above, evaluated for a config and the PX4 limits it is flown with.
struct FlyabilityLimits {
  float bank_limit_rad = 0.872665F;  ///< FW_R_LIM, 50 deg
  float l1_period_s = 20.0F;         ///< FW_L1_PERIOD
  float l1_damping = 0.75F;          ///< FW_L1_DAMPING
  float nav_acc_rad_m = 10.0F;       ///< NAV_ACC_RAD
};
struct Flyability {
  float order4_spacing_m = 0.0F;     ///< leg length of the order-4 quadrant, m
  float min_turn_radius_m = 0.0F;    ///< at the bank limit and cruise speed, m
  float acceptance_radius_m = 0.0F;  ///< max(NAV_ACC_RAD, L1 distance), m
  float min_spacing_m = 0.0F;        ///< max(2 R, acceptance radius), m
  bool ok = false;                   ///< order4_spacing_m > min_spacing_m
};
Flyability check_flyable(const HilbertPlanConfig& cfg, const FlyabilityLimits& limits = {});

}  // namespace fc
