// SPDX-License-Identifier: MIT
#include "shared/control/pwm_mapper.hpp"

#include <cmath>

namespace fc {

namespace {
float limit(float v, float lo, float hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}
}  // namespace

PwmFrame PwmMapper::map(const ActuatorCommands& commands, bool armed) {
  if (!armed) return disarmed();
  PwmFrame f;
  const float lo = static_cast<float>(config_.min_us);
  const float hi = static_cast<float>(config_.max_us);
  const float mid = 0.5F * (hi + lo);
  const float half = 0.5F * (hi - lo);
  for (std::size_t ch = 0; ch < kAuxChannels; ++ch) {
    const std::uint8_t a = config_.actuator_on_aux[ch];
    if (a >= kActuatorCount) {
      f.pulse_us[ch] = config_.disarmed_us[ch];
      continue;
    }
    const float u = commands.value[a];
    if (!std::isfinite(u)) {
      ++nonfinite_commands_;
      f.pulse_us[ch] = config_.disarmed_us[ch];
      continue;
    }
    // Throttle 0..1 spans the whole pulse range, as PX4's throttle mixer line maps it to -1..1.
    float s = a == index_of(Actuator::Thr) ? 2.0F * u - 1.0F : u;
    s = limit(s + config_.trim[ch], -1.0F, 1.0F);
    if ((config_.reverse_mask >> ch) & 1U) s = -s;
    f.pulse_us[ch] = static_cast<std::uint16_t>(std::lround(mid + s * half));
  }
  return f;
}

PwmFrame PwmMapper::disarmed() const {
  PwmFrame f;
  f.pulse_us = config_.disarmed_us;
  return f;
}

}  // namespace fc
