// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/boards/common/linker_symbols.hpp"
#include "hal/cortex_m7/mpu.hpp"

namespace fw {

/// The no-access MPU region below the main stack: sections.ld's __stack_guard_size, at the bottom
/// of DTCM (0x20000000 on both boards; the linker checks the placement and the alignment).
inline constexpr std::uint32_t kStackGuardBytes = 256;
inline constexpr std::uint32_t kStackGuardMpuRegion = 0;
inline constexpr std::uint32_t kDtcmOrigin = 0x2000'0000;
static_assert(hal::cm7::mpu::no_access(kDtcmOrigin, kStackGuardBytes).valid,
              "the stack guard must be an MPU region: a power of two >= 32 bytes, aligned");

inline hal::cm7::mpu::Region stack_guard_region() {
  return hal::cm7::mpu::no_access(
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_guard_start)),
      kStackGuardBytes);
}

/// Start-up: region kStackGuardMpuRegion = the guard, MPU on with the privileged default map.
inline void enable_stack_guard() {
  hal::cm7::mpu::enable_with_region(kStackGuardMpuRegion, stack_guard_region());
}

}  // namespace fw
