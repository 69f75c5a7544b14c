// SPDX-License-Identifier: MIT
// The float steps of the sensor effects (not part of the Cortex-M3 no-float proof, like
// failure_effect_output.cpp): the injector decides in integers which effect, which sign and how
// long since onset; this file adds the offset or the drift.
#include "shared/failure/sensor_failure_injector.hpp"

namespace fc {

float offset_output(float v, float m, bool negative) {
  return negative ? v - m : v + m;
}

void offset_output3(std::span<float, 3> v, float m, unsigned negative_axes) {
  // Unrolled (the budget image's -O2 does not unroll): a test and an add an axis.
  v[0] = offset_output(v[0], m, (negative_axes & 1U) != 0U);
  v[1] = offset_output(v[1], m, (negative_axes & 2U) != 0U);
  v[2] = offset_output(v[2], m, (negative_axes & 4U) != 0U);
}

float drift_output(float v, float rate_per_s, std::uint32_t elapsed_us, bool negative) {
  const float d = rate_per_s * (static_cast<float>(elapsed_us) * 1.0e-6F);
  return negative ? v - d : v + d;
}

}  // namespace fc
