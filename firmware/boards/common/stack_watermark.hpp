// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/boards/common/linker_symbols.hpp"

namespace fw {

/// Stack high-water mark by painting: start-up fills the unused stack with a pattern, and the
/// deepest word that no longer holds it is as far as the stack ever grew.
inline constexpr std::uint32_t kStackPaint = 0x5AC5'5AC5U;

/// Paints from the stack bottom up to `below` (the current stack pointer minus a margin). Called by
/// start-up only, before any deep call.
inline void paint_stack(const volatile std::uint32_t* below) {
  for (volatile std::uint32_t* p = __stack_bottom; p < below;) *p++ = kStackPaint;
}

/// Bytes of stack used so far (deepest extent since reset).
inline std::uint32_t stack_used_bytes() {
  const std::uint32_t* p = __stack_bottom;
  while (p < __stack_top && *p == kStackPaint) ++p;
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(p));
}

inline std::uint32_t stack_reserved_bytes() {
  return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                    reinterpret_cast<std::uintptr_t>(__stack_bottom));
}

}  // namespace fw
