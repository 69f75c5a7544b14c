// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fc {

/// Main-loop stages, shared by the firmware scheduler and the SITL runner. The enum order is the
/// execution order inside one tick: position control feeds the attitude setpoint, attitude control
/// (angle and rate loops, RCAC, mixer) feeds the failure injector, which feeds the outputs; logging
/// and telemetry then see the tick's final values.
enum class Stage : std::uint8_t {
  PositionControl = 0,  ///< L1 + TECS + mission logic -> attitude setpoint
  AttitudeControl = 1,  ///< angle P -> rate PI+FF (+RCAC) -> mixer -> outputs
  FailureChain =
      2,          ///< Markov chain + injector; evaluated every tick, steps by its own step_period
  Logging = 3,    ///< ULog / CSV records
  Telemetry = 4,  ///< MAVLink state streams
  Heartbeat = 5,  ///< MAVLink HEARTBEAT
};

inline constexpr std::size_t kStageCount = 6;

/// Base tick: PX4 v1.10 runs attitude control on every vehicle_attitude sample, ~250 Hz.
inline constexpr std::uint32_t kBaseTickUs = 4000;

struct StageDef {
  Stage stage;
  std::string_view name;
  std::uint32_t period_us;    ///< a multiple of kBaseTickUs
  std::uint32_t phase_ticks;  ///< runs on ticks where tick % (period/base) == phase: spreads load
};

/// Rates: PX4's fw_pos_control_l1 is limited to 50 Hz (set_interval_ms(20)); logging at 50 Hz; the
/// telemetry stream at 10 Hz; HEARTBEAT at 1 Hz as in PX4's mavlink module. The slow stages run on
/// different phases so no tick carries all of them. The flight application spreads one position
/// update over three ticks of its period (firmware/app/flight_app.hpp): the navigator on phase 4
/// (its own task, as PX4's navigator module, whose setpoint triplet fw_pos_control_l1 reads
/// when it runs), L1 on this stage's phase 0, 4 ms later, TECS on phase 1.
inline constexpr std::array<StageDef, kStageCount> kSchedule{{
    {Stage::PositionControl, "position_control", 20000, 0},
    {Stage::AttitudeControl, "attitude_control", kBaseTickUs, 0},
    {Stage::FailureChain, "failure_chain", kBaseTickUs, 0},
    {Stage::Logging, "logging", 20000, 1},
    {Stage::Telemetry, "telemetry", 100000, 2},
    {Stage::Heartbeat, "heartbeat", 1000000, 3},
}};

constexpr bool schedule_valid(const std::array<StageDef, kStageCount>& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (static_cast<std::size_t>(s[i].stage) != i) return false;  // indexed by Stage
    if (s[i].period_us == 0 || s[i].period_us % kBaseTickUs != 0) return false;
    if (s[i].phase_ticks >= s[i].period_us / kBaseTickUs) return false;
  }
  return true;
}
static_assert(schedule_valid(kSchedule),
              "every period a multiple of the base tick, phase inside it");

constexpr const StageDef& stage_def(Stage s) {
  return kSchedule[static_cast<std::size_t>(s)];
}

/// Period of a stage in base ticks.
constexpr std::uint32_t period_ticks(Stage s) {
  return stage_def(s).period_us / kBaseTickUs;
}

/// Stage rate, Hz (periods divide 1 s exactly for every stage in the table).
constexpr std::uint32_t rate_hz(Stage s) {
  return 1000000U / stage_def(s).period_us;
}

/// True when `s` runs on base tick number `tick_index` (tick 0 at time 0).
constexpr bool due(Stage s, std::uint64_t tick_index) {
  return tick_index % period_ticks(s) == stage_def(s).phase_ticks;
}

static_assert(rate_hz(Stage::AttitudeControl) == 250 && rate_hz(Stage::PositionControl) == 50);

}  // namespace fc
