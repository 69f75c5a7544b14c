// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <span>
#include <string_view>

#include "shared/params/param_store.hpp"

namespace fc {

/// A named failure profile: a list of FW_AF_* values applied on top of the parameter defaults
/// (`store.set_all(profile.params)`).
/// Each profile names every parameter that shapes the failures (effects, table, injection point,
/// chain probabilities and rate), so applying it gives the same failures whatever the defaults.
struct FailureProfile {
  std::string_view name;
  std::string_view summary;  ///< one line
  std::span<const ParamAssignment> params;
};

namespace profile_detail {

/// Lock-in-place on every actuator, rules table, actuator injection point, 1 Hz.
inline constexpr std::array<ParamAssignment, 18> kLock{{
    {"FW_AF_LB_PROB", 0.3F},
    {"FW_AF_GS_PROB", 0.4F},
    {"FW_AF_TRANS_FREQ", 1.0F},
    {"FW_AF_MAX_ORDER", 3.0F},
    {"FW_AF_TABLE", 0.0F},
    {"FW_AF_INJECT", 0.0F},
    {"FW_AF_VAL_AIL_L", 0.0F},
    {"FW_AF_VAL_AIL_R", 0.0F},
    {"FW_AF_VAL_ELE", 0.0F},
    {"FW_AF_VAL_THR", 0.0F},
    {"FW_AF_VAL_RUD", 0.0F},
    {"FW_AF_MODE_AIL_L", 0.0F},
    {"FW_AF_MODE_AIL_R", 0.0F},
    {"FW_AF_MODE_ELE", 0.0F},
    {"FW_AF_MODE_THR", 0.0F},
    {"FW_AF_MODE_RUD", 0.0F},
    {"FW_AF_STUCK_FRAC", 1.0F},
    {"FW_AF_LOE_K", 0.0F},
}};

/// The default (chosen from measurements, see sim/experiment/README.md, "The default failure
/// profile"): ailerons stuck at a random position within half travel, rudder hard-over, throttle
/// out (motor off), elevator locked in place (a random or hard-over elevator crashed most
/// flights), the chain stepping at 0.5 Hz. Kept equal to the FW_AF_* defaults by a test.
inline constexpr std::array<ParamAssignment, 18> kPhysical{{
    {"FW_AF_LB_PROB", 0.3F},
    {"FW_AF_GS_PROB", 0.4F},
    {"FW_AF_TRANS_FREQ", 0.5F},
    {"FW_AF_MAX_ORDER", 3.0F},
    {"FW_AF_TABLE", 0.0F},
    {"FW_AF_INJECT", 0.0F},
    {"FW_AF_VAL_AIL_L", 0.0F},
    {"FW_AF_VAL_AIL_R", 0.0F},
    {"FW_AF_VAL_ELE", 0.0F},
    {"FW_AF_VAL_THR", 0.0F},
    {"FW_AF_VAL_RUD", 0.0F},
    {"FW_AF_MODE_AIL_L", 4.0F},
    {"FW_AF_MODE_AIL_R", 4.0F},
    {"FW_AF_MODE_ELE", 0.0F},
    {"FW_AF_MODE_THR", 1.0F},
    {"FW_AF_MODE_RUD", 3.0F},
    {"FW_AF_STUCK_FRAC", 0.5F},
    {"FW_AF_LOE_K", 0.5F},
}};

/// The 2023 failure module: its 15-state table, on the control channels before the mixer, every
/// failure the `zero` effect (the channel's command set to 0, as the 2023 module's broken-link
/// failure did), stepping at 1 Hz with lp 0.3, gp 0.4.
inline constexpr std::array<ParamAssignment, 18> kPaper2023{{
    {"FW_AF_LB_PROB", 0.3F},
    {"FW_AF_GS_PROB", 0.4F},
    {"FW_AF_TRANS_FREQ", 1.0F},
    {"FW_AF_MAX_ORDER", 3.0F},
    {"FW_AF_TABLE", 1.0F},
    {"FW_AF_INJECT", 1.0F},
    {"FW_AF_VAL_AIL_L", 0.0F},
    {"FW_AF_VAL_AIL_R", 0.0F},
    {"FW_AF_VAL_ELE", 0.0F},
    {"FW_AF_VAL_THR", 0.0F},
    {"FW_AF_VAL_RUD", 0.0F},
    {"FW_AF_MODE_AIL_L", 1.0F},
    {"FW_AF_MODE_AIL_R", 1.0F},
    {"FW_AF_MODE_ELE", 1.0F},
    {"FW_AF_MODE_THR", 1.0F},
    {"FW_AF_MODE_RUD", 1.0F},
    {"FW_AF_STUCK_FRAC", 1.0F},
    {"FW_AF_LOE_K", 0.0F},
}};

inline constexpr std::array<FailureProfile, 3> kProfiles{{
    {"physical",
     "default: ailerons stuck within half travel, rudder hard-over, motor off, elevator locked; "
     "0.5 Hz",
     kPhysical},
    {"lock", "every failed actuator locked where it was (lock-in-place)", kLock},
    {"paper2023",
     "the 2023 module: its 15-state table on the control channels, every failure `zero` "
     "(the channel's command set to 0, its broken link)",
     kPaper2023},
}};

}  // namespace profile_detail

constexpr std::span<const FailureProfile> failure_profiles() {
  return profile_detail::kProfiles;
}

/// The profile named `name`, or nullptr.
constexpr const FailureProfile* find_failure_profile(std::string_view name) {
  for (const FailureProfile& p : profile_detail::kProfiles) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

}  // namespace fc
