// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "shared/core/actuator.hpp"
#include "shared/mavlink/hil_actuator_controls.hpp"

namespace fw {

/// HIL_ACTUATOR_CONTROLS.controls[] layout of this link: index i = fc::Actuator i, i.e.
///   0 AIL_L, 1 AIL_R, 2 ELE, 3 THR, 4 RUD; 5..15 unused (0).
/// Surfaces in [-1, 1], throttle in [0, 1], as PX4's HITL scaling gives them
/// ((pwm-1500)/500 and (pwm-1000)/1000); the throttle sits at index 3 as in PX4's HITL layout.
inline constexpr std::size_t kHilThrottleIndex = fc::index_of(fc::Actuator::Thr);
static_assert(kHilThrottleIndex == 3, "PX4 HITL puts the throttle at index 3");

inline std::array<float, fc::mavlink::HilActuatorControls::kControls> to_hil_controls(
    const fc::ActuatorCommands& c) {
  std::array<float, fc::mavlink::HilActuatorControls::kControls> out{};
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
    const float lo = i == kHilThrottleIndex ? 0.0F : -1.0F;
    out[i] = std::isfinite(c.value[i]) ? std::clamp(c.value[i], lo, 1.0F) : 0.0F;
  }
  return out;
}

/// The receiving side: false (and `out` untouched) when a value is not finite or out of range.
inline bool from_hil_controls(
    std::span<const float, fc::mavlink::HilActuatorControls::kControls> in,
    fc::ActuatorCommands& out) {
  fc::ActuatorCommands c;
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
    const float lo = i == kHilThrottleIndex ? 0.0F : -1.0F;
    if (!std::isfinite(in[i]) || in[i] < lo || in[i] > 1.0F) return false;
    c.value[i] = in[i];
  }
  out = c;
  return true;
}

}  // namespace fw
