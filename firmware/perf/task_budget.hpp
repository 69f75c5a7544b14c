// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fw {

/// Tasks of the flight application whose cost is counted (PerfCounter per task).
enum class Task : std::uint8_t {
  Tick = 0,      ///< the 250 Hz tick after the input (with sensors: after the estimator)
  Position = 1,  ///< L1 + TECS + mission: one 50 Hz update, its three ticks' parts together
  Attitude = 2,  ///< angle P + rate PI/FF (PX4 laws) and trims
  Rcac = 3,      ///< all five RCAC channels
  Mixer = 4,     ///< roll/pitch/yaw/throttle -> actuators
  FailureChain =
      5,         ///< the Markov chain's decision (switch, step when due: fc::FailureSystem::decide)
  Injector = 6,  ///< failure effects on the actuator commands (fc::FailureSystem::inject)
  MavlinkParse = 7,  ///< fc::mavlink::Parser, per byte received (counted by the board's link, not
                     ///< by FlightApp)
  Estimator = 8,     ///< the onboard EKF (fc::Ekf: pushes and update), first task of a sensor tick
  SensorInjector = 9,  ///< sensor failure effects on the samples, before the estimator (every
                       ///< sensor tick; effects with the joint chain: fw::inject_sensor_failures)
  ImuVote = 10,        ///< the gyro and accelerometer voters (fw::ImuSelection), every sensor tick
};
inline constexpr std::size_t kTaskCount = 11;

struct TaskBudget {
  Task task;
  std::string_view name;
  /// MAVLink name: NAMED_VALUE_FLOAT names hold 10 characters and "_max" / "_avg" is appended
  std::string_view short_name;
  std::uint32_t budget;  ///< worst case allowed, Cortex-M7 instructions (QEMU -icount) per call
};

/// The one place budgets live; the figures measured over the budget replay (the budget_flight
/// trace, seed 1, the image's -O2) are given with each. Tick <= 4,400 instructions (3,880
/// measured, 3,920 on the tree before the thirteenth round of firmware/budget/README.md: 12 % over
/// the worst, some 20 us at 216 MHz, < 1% of the 4 ms period; the target for room is 4,000): the
/// application after its input, so the whole tick on a state input; on a sensor input the
/// estimator before it is counted apart (Task::Estimator <= 15,000, measured 12,960 worst over the
/// replay); position control <= 1,400 per 50 Hz update, its three parts on three ticks together
/// (judged on the budget image's position bench, the parts alone to within a few instructions:
/// 1,192 worst, 1,089 mean, the target 1,200 met; the application's own counter, which also
/// times its glue around the parts and reads each part to within one 40-instruction step, reads
/// 1,280-1,320 on boards too, within this budget); RCAC <= 1,400
/// (1,280-1,320 measured worst); failure step <= 200 (the actuator chain's 90-100 and the joint
/// chain's 164-168 measured), injector <= 150 (110-120 measured), sensor injector <= 140 (120
/// measured, in place: no copy of the samples), IMU vote <= 600 (480 measured). The PX4 laws get
/// the reference costs of PX4 v1.10's ECL on the same QEMU board with headroom (885 instructions
/// for attitude + rate, 1,491 for L1 and 752 for TECS per update).
inline constexpr std::array<TaskBudget, kTaskCount> kTaskBudgets{{
    {Task::Tick, "tick", "tick", 4400},
    {Task::Position, "position_control", "pos", 1400},
    {Task::Attitude, "attitude_rate", "att", 1200},
    {Task::Rcac, "rcac", "rcac", 1400},
    {Task::Mixer, "mixer", "mix", 300},
    // Either chain's decision: the actuator chain's (90-100 worst in the budget image's batches
    // of 4, the switch-on tick or a step; 38 mean) and the joint chain's with sensor onsets (168
    // worst, one call at a time on its fine timer, 44 mean) are under it, the joint chain's
    // worst with 16 % to spare. The next step's word and state are drawn on a tick without a
    // step (shared/failure/README.md), so a step's tick takes them.
    {Task::FailureChain, "failure_chain", "fchn", 200},
    // fc::FailureSystem::inject: 110-120 worst (an onset with others failed, or a tick that
    // draws half a word ahead for the next onsets), 56 mean, in the batches of 4; 150 leaves
    // 20 % over the worst (the target for the measured worst is 120).
    {Task::Injector, "injector", "inj", 150},
    // Per byte, as the mean over one frame (a frame's cost / its length): the counter's
    // 40-instruction resolution cannot time one byte. A starting budget of ours (PX4 gives
    // the parser no number).
    {Task::MavlinkParse, "mavlink_parse_byte", "mav", 150},
    // fc::Ekf per 250 Hz tick (pushes and update). Measured over the budget replay (the
    // budget_flight trace, seed 1, 18,240 ticks flown on the estimate, the image's -O2): 12,960
    // worst, 9,094 mean; 15,000 (the target for the estimator) leaves 14 %. PX4 v1.10's EKF
    // measures 25,868 mean and 163,600 worst per update on that board.
    {Task::Estimator, "estimator", "ekf", 15000},
    // fw::inject_sensor_failures on the drivers' buffer, in place, with the joint chain
    // (FW_AF_SNS_EN = 1) and a sensor failed (nothing is applied otherwise), over the budget
    // image's joint profile (fine timer): 120 worst, 37 mean; 140 leaves 17 %, within the
    // chain's 200. (The whole-sample copy it replaced made it 276-292 / 94-100 with two IMUs.)
    {Task::SensorInjector, "sensor_injector", "sinj", 140},
    // fw::ImuSelection: both IMUs' samples into the gyro and accelerometer voters and the vote,
    // every sensor tick before the estimator (PX4's sensors module in front of ekf2). Measured
    // over the budget replay (two IMUs, nothing failed): 480 worst, 443 mean (600 / 576 before
    // the stale test ran from the last axis back); 600 leaves 20 %.
    {Task::ImuVote, "imu_vote", "vote", 600},
}};

/// Longest short name: NAMED_VALUE_FLOAT's 10 characters less the 4 of "_max" / "_avg".
inline constexpr std::size_t kPerfShortNameMax = 6;

constexpr bool budgets_valid() {
  for (std::size_t i = 0; i < kTaskCount; ++i) {
    const TaskBudget& b = kTaskBudgets[i];
    if (static_cast<std::size_t>(b.task) != i || b.budget == 0 || b.name.empty() ||
        b.short_name.empty() || b.short_name.size() > kPerfShortNameMax) {
      return false;
    }
  }
  return true;
}
static_assert(budgets_valid(), "indexed by Task, every budget, name and short name set");

constexpr const TaskBudget& budget_of(Task t) {
  return kTaskBudgets[static_cast<std::size_t>(t)];
}

}  // namespace fw
