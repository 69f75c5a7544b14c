// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <span>
#include <string_view>

#include "shared/core/actuator.hpp"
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

/// What a profile sets; every field has the value of the lock-in-place profile unless given.
/// Per-actuator arrays in the order AIL_L, AIL_R, ELE, THR, RUD (the parameters' suffixes).
struct ProfileValues {
  float lb_prob = 0.3F;
  float gs_prob = 0.4F;
  float trans_freq_hz = 1.0F;
  float max_order = 3.0F;
  float table = 0.0F;   ///< FW_AF_TABLE: 0 rules, 1 the 2023 module's
  float inject = 0.0F;  ///< FW_AF_INJECT: 0 after the mixer, 1 on the control channels
  std::array<float, kActuatorCount> value{};
  /// FW_AF_MODE_*: the FailureEffect's number (0 hold, 1 zero, 2 value, 3 hard-over, 4 random, 5
  /// loe)
  std::array<float, kActuatorCount> mode{};
  float stuck_frac = 1.0F;
  float loe_k = 0.0F;
};

constexpr std::array<ParamAssignment, 18> assignments(const ProfileValues& v) {
  return {{
      {"FW_AF_LB_PROB", v.lb_prob},
      {"FW_AF_GS_PROB", v.gs_prob},
      {"FW_AF_TRANS_FREQ", v.trans_freq_hz},
      {"FW_AF_MAX_ORDER", v.max_order},
      {"FW_AF_TABLE", v.table},
      {"FW_AF_INJECT", v.inject},
      {"FW_AF_VAL_AIL_L", v.value[0]},
      {"FW_AF_VAL_AIL_R", v.value[1]},
      {"FW_AF_VAL_ELE", v.value[2]},
      {"FW_AF_VAL_THR", v.value[3]},
      {"FW_AF_VAL_RUD", v.value[4]},
      {"FW_AF_MODE_AIL_L", v.mode[0]},
      {"FW_AF_MODE_AIL_R", v.mode[1]},
      {"FW_AF_MODE_ELE", v.mode[2]},
      {"FW_AF_MODE_THR", v.mode[3]},
      {"FW_AF_MODE_RUD", v.mode[4]},
      {"FW_AF_STUCK_FRAC", v.stuck_frac},
      {"FW_AF_LOE_K", v.loe_k},
  }};
}

/// Lock-in-place on every actuator, rules table, actuator injection point, 1 Hz.
inline constexpr std::array<ParamAssignment, 18> kLock = assignments({});

/// The default (chosen from measurements, see sim/experiment/README.md, "The default failure
/// profile"): ailerons stuck at a random position within half travel, rudder hard-over, throttle
/// out (motor off), elevator locked in place (a random or hard-over elevator crashed most
/// flights), the chain stepping at 0.5 Hz. Kept equal to the FW_AF_* defaults by a test.
inline constexpr std::array<ParamAssignment, 18> kPhysical =
    assignments({.trans_freq_hz = 0.5F,
                 .mode = {4.0F, 4.0F, 0.0F, 1.0F, 3.0F},
                 .stuck_frac = 0.5F,
                 .loe_k = 0.5F});

/// The 2023 failure module: its 15-state table, on the control channels before the mixer, every
/// failure the `zero` effect (the channel's command set to 0, as the 2023 module's broken-link
/// failure did), stepping at 1 Hz with lp 0.3, gp 0.4.
inline constexpr std::array<ParamAssignment, 18> kPaper2023 =
    assignments({.table = 1.0F, .inject = 1.0F, .mode = {1.0F, 1.0F, 1.0F, 1.0F, 1.0F}});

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
