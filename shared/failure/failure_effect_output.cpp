// SPDX-License-Identifier: MIT
// The float steps of the failure effects (not part of the Cortex-M3 no-float proof, like
// failure_config.cpp): the injector decides in integers which effect, which sign and which Q31
// position; this file turns a position into a command and scales a command for LOE. Both are
// single IEEE-754 operations or exact ones, so host and Cortex-M7 give the same bits.
#include "shared/failure/failure_injector.hpp"

namespace fc {

StuckPositions stuck_positions(std::int32_t q31) {
  const float fraction = static_cast<float>(q31) * 0x1p-31F;  // exact scaling of a rounded int
  // Throttle travels [0, 1]: centre 0.5, half travel 0.5 (0.5 * x is exact).
  return {fraction, 0.5F + 0.5F * fraction};
}

float stuck_position(std::size_t i, std::int32_t q31) {
  const StuckPositions p = stuck_positions(q31);
  return i == index_of(Actuator::Thr) ? p.throttle : p.surface;
}

float loe_output(float commanded, float k) {
  return k * commanded;
}

}  // namespace fc
