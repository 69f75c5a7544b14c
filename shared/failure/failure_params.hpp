// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/failure/failure_effect.hpp"
#include "shared/params/param_def.hpp"

namespace fc {

/// Largest FW_AF_MODE_<ACT> value: follows the effect enum.
inline constexpr float kFailureModeMax = static_cast<float>(kFailureEffectCount - 1U);
inline constexpr float kFailureInjectMax = static_cast<float>(kFailureInjectionPointCount - 1U);
inline constexpr float kFailureTableMax = static_cast<float>(kFailureTableKindCount - 1U);

/// Parameters of the compound failure model and injector. The defaults are the "physical" failure
/// profile (failure_profile.hpp; chosen from measurements, see sim/experiment/README.md). The
/// probabilities keep the seed module's names and defaults; integers are stored as float and are
/// exact up to 2^24 (hence FW_AF_SEED's max).
inline constexpr std::array<ParamDef, 22> kFailureParams{{
    {"FW_AF_EN", ParamType::Int32, 1.0F, 0.0F, 1.0F, "",
     "Failure injection enabled (the RC switch still gates it); 0 = always pass-through"},
    {"FW_AF_LB_PROB", ParamType::Float, 0.3F, 0.0F, 1.0F, "",
     "Loop-back probability: stay in the current failure state at a step"},
    {"FW_AF_GS_PROB", ParamType::Float, 0.4F, 0.0F, 1.0F, "",
     "Probability of returning to ground (no failure) at a step; LB + GS <= 1"},
    {"FW_AF_TRANS_FREQ", ParamType::Float, 0.5F, 0.01F, 100.0F, "Hz",
     "Markov chain step rate after the switch turns on (the 2023 module: 1)"},
    {"FW_AF_MAX_ORDER", ParamType::Int32, 3.0F, 1.0F, 5.0F, "",
     "Most actuators failed at once (forbidden pairs cap it at 3)"},
    {"FW_AF_SEED", ParamType::Int32, 1.0F, 0.0F, 16777215.0F, "",
     "PRNG seed; the same seed gives the same failure sequence for every controller"},
    {"FW_AF_RC_CHAN", ParamType::Int32, 8.0F, 5.0F, 18.0F, "",
     "RC channel of the failure switch (1-based; 1-4 are the sticks)"},
    {"FW_AF_RC_THRESH", ParamType::Int32, 1500.0F, 900.0F, 2100.0F, "us",
     "Failure switch is on when the RC pulse is above this"},
    {"FW_AF_MODE_AIL_L", ParamType::Int32, 4.0F, 0.0F, kFailureModeMax, "",
     "Left aileron failure effect: 0 hold, 1 zero (float), 2 value, 3 hard-over, 4 random stuck, 5 "
     "LOE"},
    {"FW_AF_MODE_AIL_R", ParamType::Int32, 4.0F, 0.0F, kFailureModeMax, "",
     "Right aileron failure effect: 0 hold, 1 zero (float), 2 value, 3 hard-over, 4 random stuck, "
     "5 LOE"},
    {"FW_AF_MODE_ELE", ParamType::Int32, 0.0F, 0.0F, kFailureModeMax, "",
     "Elevator failure effect: 0 hold, 1 zero (float), 2 value, 3 hard-over, 4 random stuck, 5 "
     "LOE"},
    {"FW_AF_MODE_THR", ParamType::Int32, 1.0F, 0.0F, kFailureModeMax, "",
     "Throttle failure effect: 0 hold, 1 zero (float), 2 value, 3 hard-over, 4 random stuck, 5 "
     "LOE"},
    {"FW_AF_MODE_RUD", ParamType::Int32, 3.0F, 0.0F, kFailureModeMax, "",
     "Rudder failure effect: 0 hold, 1 zero (float), 2 value, 3 hard-over, 4 random stuck, 5 LOE"},
    {"FW_AF_VAL_AIL_L", ParamType::Float, 0.0F, -1.0F, 1.0F, "",
     "Left aileron stuck command for effect 2 (normalised)"},
    {"FW_AF_VAL_AIL_R", ParamType::Float, 0.0F, -1.0F, 1.0F, "",
     "Right aileron stuck command for effect 2 (normalised)"},
    {"FW_AF_VAL_ELE", ParamType::Float, 0.0F, -1.0F, 1.0F, "",
     "Elevator stuck command for effect 2 (normalised)"},
    {"FW_AF_VAL_THR", ParamType::Float, 0.0F, 0.0F, 1.0F, "",
     "Throttle stuck command for effect 2 (0..1)"},
    {"FW_AF_VAL_RUD", ParamType::Float, 0.0F, -1.0F, 1.0F, "",
     "Rudder stuck command for effect 2 (normalised)"},
    {"FW_AF_STUCK_FRAC", ParamType::Float, 0.5F, 0.0F, 1.0F, "",
     "Random stuck (effect 4): uniform within +/- this fraction of half travel about the centre"},
    {"FW_AF_LOE_K", ParamType::Float, 0.5F, 0.0F, 1.0F, "",
     "Loss of effectiveness (effect 5): output = this factor * command (0 = none left)"},
    {"FW_AF_TABLE", ParamType::Int32, 0.0F, 0.0F, kFailureTableMax, "",
     "Transition table: 0 generated from the rules, 1 the 2023 module's 15-state table"},
    {"FW_AF_INJECT", ParamType::Int32, 0.0F, 0.0F, kFailureInjectMax, "",
     "Injection point: 0 actuators after the mixer, 1 control channels before it (2023 module)"},
}};
static_assert(param_table_valid(kFailureParams));

}  // namespace fc
