// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/cortex_m7/mmio.hpp"

/// ARMv7-M protected memory system (PMSAv7, ARMv7-M ARM B3.5), as on the Cortex-M7 of the STM32F7
/// and of QEMU's mps2-an500.
namespace hal::cm7::mpu {

using mmio::Bit;
using mmio::Field;
using mmio::Reg32;

using TYPE = Reg32<0xE000'ED90>;  ///< DREGION [15:8]: number of regions (0: no MPU)
using CTRL = Reg32<0xE000'ED94>;
using RNR = Reg32<0xE000'ED98>;
using RBAR = Reg32<0xE000'ED9C>;
using RASR = Reg32<0xE000'EDA0>;

namespace type {
using DREGION = Field<8, 8>;
}  // namespace type
namespace ctrl {
using ENABLE = Bit<0>;
using HFNMIENA = Bit<1>;    ///< 0: the MPU is off in HardFault and NMI handlers
using PRIVDEFENA = Bit<2>;  ///< the default memory map for privileged code where no region matches
}  // namespace ctrl
namespace rasr {
using ENABLE = Bit<0>;
using SIZE = Field<1, 5>;  ///< region of 2^(SIZE + 1) bytes, SIZE >= 4 (32 bytes)
using AP = Field<24, 3>;   ///< 0b000: no access, privileged or not
using XN = Bit<28>;
}  // namespace rasr

/// One region's RBAR/RASR values. Valid only when the size is a power of two of at least 32 bytes
/// and the base is aligned to it (ARMv7-M); `valid` says so, callers static_assert it.
struct Region {
  std::uint32_t rbar = 0;
  std::uint32_t rasr = 0;
  bool valid = false;
};

constexpr unsigned log2_exact(std::uint32_t v) {
  unsigned n = 0;
  while (v > 1U && (v & 1U) == 0U) {
    v >>= 1U;
    ++n;
  }
  return v == 1U ? n : 0U;
}

/// A region nothing may read, write or execute: a guard. Accesses fault (MemManage, DACCVIOL; on
/// exception entry MSTKERR).
constexpr Region no_access(std::uint32_t base, std::uint32_t size) {
  const unsigned bits = log2_exact(size);
  if (bits < 5U || base % size != 0U) return {};
  return {
      base,
      rasr::XN::kMask | rasr::AP::place(0b000) | rasr::SIZE::place(bits - 1U) | rasr::ENABLE::kMask,
      true};
}
static_assert(no_access(0x2000'0000, 256).valid &&
              no_access(0x2000'0000, 256).rasr == 0x1000'000FU);
static_assert(no_access(0x2000'0000, 32).rasr == 0x1000'0009U);
static_assert(!no_access(0x2000'0000, 16).valid && !no_access(0x2000'0020, 256).valid &&
              !no_access(0x2000'0000, 96).valid);

/// Programs region `number` and turns the MPU on with the default map for privileged code (all of
/// this firmware runs privileged), so only the regions' own rules are added. The MPU stays off in
/// HardFault/NMI (HFNMIENA = 0): the last-resort handlers can read anything.
inline void enable_with_region(std::uint32_t number, const Region& r) {
  dsb();
  CTRL::write(0);
  RNR::write(number);
  RBAR::write(r.rbar);
  RASR::write(r.rasr);
  CTRL::write(ctrl::PRIVDEFENA::kMask | ctrl::ENABLE::kMask);
  dsb();
  isb();
}

}  // namespace hal::cm7::mpu
