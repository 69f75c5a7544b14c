// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fc {

/// What a failed actuator (or, with the channel injection point, a failed control channel) does.
/// The numbers are the values of the FW_AF_MODE_<ACT> parameters; never renumber (logs, profiles).
enum class FailureEffect : std::uint8_t {
  Hold = 0,      ///< lock-in-place: stuck at the command it had at onset (the paper's "gum")
  Zero = 1,      ///< float: surface at neutral (0), motor off (THR 0); the paper's broken link
  Value = 2,     ///< stuck at FW_AF_VAL_<ACT>
  HardOver = 3,  ///< stuck at the + or - travel limit; the sign is drawn at onset
  Random = 4,    ///< stuck at a position drawn uniformly at onset within +/- FW_AF_STUCK_FRAC of
                 ///< half travel about the centre (surfaces 0 +/- frac, THR 0.5 +/- 0.5 frac)
  Loe = 5,       ///< loss of effectiveness: command scaled toward neutral by FW_AF_LOE_K
};

struct FailureEffectDef {
  FailureEffect effect;
  std::string_view name;
};

/// Every effect once, in enum order: the parameter range and the CLI follow this table.
inline constexpr std::array<FailureEffectDef, 6> kFailureEffectDefs{{
    {FailureEffect::Hold, "hold"},
    {FailureEffect::Zero, "zero"},
    {FailureEffect::Value, "value"},
    {FailureEffect::HardOver, "hardover"},
    {FailureEffect::Random, "random"},
    {FailureEffect::Loe, "loe"},
}};

constexpr bool effect_defs_in_order() {
  for (std::size_t i = 0; i < kFailureEffectDefs.size(); ++i) {
    if (static_cast<std::size_t>(kFailureEffectDefs[i].effect) != i) return false;
  }
  return true;
}
static_assert(effect_defs_in_order(), "kFailureEffectDefs must list the enum in order, no gaps");

inline constexpr std::uint8_t kFailureEffectCount =
    static_cast<std::uint8_t>(kFailureEffectDefs.size());

constexpr std::string_view to_string(FailureEffect e) {
  const auto i = static_cast<std::size_t>(e);
  return i < kFailureEffectDefs.size() ? kFailureEffectDefs[i].name : std::string_view{"?"};
}

/// True for the effects that draw from the effect stream at onset.
constexpr bool draws_at_onset(FailureEffect e) {
  return e == FailureEffect::HardOver || e == FailureEffect::Random;
}

/// Where the injector acts (FW_AF_INJECT).
enum class FailureInjectionPoint : std::uint8_t {
  Actuator = 0,  ///< after the mixer, on AIL_L, AIL_R, ELE, THR, RUD (physical)
  Channel = 1,   ///< before the mixer, on roll, pitch, yaw, throttle, flaps (the 2023 module)
};
inline constexpr std::uint8_t kFailureInjectionPointCount = 2;

constexpr std::string_view to_string(FailureInjectionPoint p) {
  return p == FailureInjectionPoint::Actuator ? "actuator" : "channel";
}

/// Which transition table the chain uses (FW_AF_TABLE).
enum class FailureTableKind : std::uint8_t {
  Rules = 0,      ///< generated from the rules (max order, forbidden pairs, p_loop, p_ground)
  Paper2023 = 1,  ///< the 2023 module's fixed 15-state table, built from p_loop and p_ground
};
inline constexpr std::uint8_t kFailureTableKindCount = 2;

constexpr std::string_view to_string(FailureTableKind k) {
  return k == FailureTableKind::Rules ? "rules" : "paper2023";
}

}  // namespace fc
