// SPDX-License-Identifier: MIT
#include "shared/control/mixer.hpp"

#include <array>
#include <cmath>

namespace fc {

namespace {
float limit(float v, float lo, float hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}
}  // namespace

ActuatorCommands Mixer::mix(const ControlDemand& d) {
  const std::array<float, 4> in{d.roll, d.pitch, d.yaw, d.throttle};
  std::array<bool, 4> finite{};
  for (std::size_t i = 0; i < in.size(); ++i) {
    finite[i] = std::isfinite(in[i]);
    if (!finite[i]) ++nonfinite_inputs_;
  }
  ActuatorCommands out;
  for (std::size_t k = 0; k < kActuatorCount; ++k) {
    const MixerOutput& o = config_.outputs[k];
    const std::size_t i = static_cast<std::size_t>(o.input);
    // A bad input leaves the surface at its trim rather than letting NaN reach a servo.
    const float scaled = finite[i] ? in[i] * (in[i] < 0.0F ? o.neg_scale : o.pos_scale) : 0.0F;
    out.value[k] = limit(scaled + o.offset, o.min, o.max);
  }
  return out;
}

}  // namespace fc
