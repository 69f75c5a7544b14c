// SPDX-License-Identifier: MIT
// fc::fast_max / fast_min / fast_clamp on the target, where they are FPv5's VMAXNM / VMINNM (on
// the host they are std::max / std::min / std::clamp themselves): std's values for every finite
// argument, and the two documented differences.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/boards/common/self_test.hpp"
#include "shared/core/fast_min_max.hpp"

FW_SELF_TEST(fast_min_max_are_std_for_finite_arguments) {
  t.check(fc::kFpuHasMaxNum, "the Cortex-M7 build has maxNum / minNum (FC_FPU_MAXNM=1)");
  // volatile: evaluated on the target's FPU, not folded at compile time.
  static constexpr std::array<float, 11> kValues{-3.0e38F, -7.5F, -1.0F, -1.0e-30F, 1.0e-40F, 0.0F,
                                                 1.0e-30F, 0.25F, 1.0F,  7.5F,      3.0e38F};
  std::uint32_t wrong = 0;
  for (const float a : kValues) {
    for (const float b : kValues) {
      volatile float va = a;
      volatile float vb = b;
      if (fc::fast_max(va, vb) != std::max(a, b)) ++wrong;
      if (fc::fast_min(va, vb) != std::min(a, b)) ++wrong;
      for (const float x : kValues) {
        if (a > b) continue;  // clamp's precondition lo <= hi
        volatile float vx = x;
        if (fc::fast_clamp(vx, va, vb) != std::clamp(x, a, b)) ++wrong;
      }
    }
  }
  if (!t.check(wrong == 0U, "equal to std::max / min / clamp on 11 x 11 (x 11) finite values")) {
    fw::TextBuffer<64> line;
    line << "    differing results=";
    line.dec(wrong) << "\n";
    t.write(line.view());
  }
  // maxNum's conventions (fast_min_max.hpp): a NaN gives the other argument; +0 beats -0.
  volatile float nan = std::numeric_limits<float>::quiet_NaN();
  volatile float neg_zero = -0.0F;
  t.check(fc::fast_max(nan, 2.0F) == 2.0F && fc::fast_min(nan, 2.0F) == 2.0F,
          "a NaN argument gives the other one");
  t.check(!std::signbit(fc::fast_max(neg_zero, 0.0F)) && std::signbit(fc::fast_min(0.0F, neg_zero)),
          "max(-0, +0) is +0 and min(+0, -0) is -0");
}
