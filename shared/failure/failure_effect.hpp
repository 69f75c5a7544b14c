// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string_view>

namespace fc {

/// What a failed actuator does. The numbers are the values of the FW_AF_MODE_<ACT> parameters.
enum class FailureEffect : std::uint8_t {
  Hold = 0,   ///< stuck at the command it had at onset (the paper's "gum"; the default)
  Zero = 1,   ///< command 0: the broken link the paper's code used (THR 0 = idle)
  Value = 2,  ///< stuck at FW_AF_VAL_<ACT>
};

inline constexpr std::uint8_t kFailureEffectCount = 3;

constexpr std::string_view to_string(FailureEffect e) {
  switch (e) {
    case FailureEffect::Hold:
      return "hold";
    case FailureEffect::Zero:
      return "zero";
    case FailureEffect::Value:
      return "value";
  }
  return "?";
}

}  // namespace fc
