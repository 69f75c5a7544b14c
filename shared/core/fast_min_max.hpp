// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>

// FC_FPU_MAXNM=1: the FPU has IEEE 754-2008 maxNum / minNum in one instruction (FPv5's VMAXNM /
// VMINNM on the Cortex-M7; toolchain/cortex-m7.cmake defines it). Elsewhere (the host, whose
// x86-64 baseline has no such instruction and would call libm's fmaxf) the functions below are
// std::max / std::min / std::clamp themselves, so the host's flights keep their bits.
#ifndef FC_FPU_MAXNM
#define FC_FPU_MAXNM 0
#endif

namespace fc {

inline constexpr bool kFpuHasMaxNum = FC_FPU_MAXNM != 0;

/// std::max(a, b) for finite a and b, one instruction where the FPU has maxNum (against four:
/// compare, status move, `it`, conditional move). There, a NaN argument gives the other one and
/// max(-0, +0) is +0; use std::max where either can matter.
inline float fast_max(float a, float b) {
  if constexpr (kFpuHasMaxNum) {
    return __builtin_fmaxf(a, b);
  } else {
    return std::max(a, b);
  }
}

/// std::min(a, b) for finite a and b, as fast_max (there, min(-0, +0) is -0).
inline float fast_min(float a, float b) {
  if constexpr (kFpuHasMaxNum) {
    return __builtin_fminf(a, b);
  } else {
    return std::min(a, b);
  }
}

/// std::clamp(x, lo, hi) for finite arguments: two instructions where the FPU has maxNum /
/// minNum (against seven). As libstdc++'s clamp, min(max(x, lo), hi): lo > hi gives hi.
inline float fast_clamp(float x, float lo, float hi) {
  return fast_min(fast_max(x, lo), hi);
}

}  // namespace fc
