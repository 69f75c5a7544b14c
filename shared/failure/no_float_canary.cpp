// SPDX-License-Identifier: MIT
// Not flight code: float arithmetic on purpose, so the no-float check is seen to catch it.
extern "C" float fc_failure_canary_scale(float x, float k) {
  return x * k + 0.5F;
}
