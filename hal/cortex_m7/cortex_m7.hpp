// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"

/// Cortex-M7 core peripherals (ARMv7-M ARM, Cortex-M7 TRM). Used by both Cortex-M7 boards: the
/// STM32F765 of the Pixhawk 4 and QEMU's mps2-an500.
namespace hal::cm7 {

using mmio::Bit;
using mmio::Field;
using mmio::Reg32;

// System control block.
using CPUID = Reg32<0xE000'ED00>;
using ICSR = Reg32<0xE000'ED04>;
using VTOR = Reg32<0xE000'ED08>;
using AIRCR = Reg32<0xE000'ED0C>;
using CCR = Reg32<0xE000'ED14>;
using SHCSR = Reg32<0xE000'ED24>;
using CFSR = Reg32<0xE000'ED28>;  ///< MMFSR [7:0], BFSR [15:8], UFSR [31:16]
using HFSR = Reg32<0xE000'ED2C>;
using MMFAR = Reg32<0xE000'ED34>;
using BFAR = Reg32<0xE000'ED38>;
using CPACR = Reg32<0xE000'ED88>;
using CCSIDR = Reg32<0xE000'ED80>;
using CSSELR = Reg32<0xE000'ED84>;
using DEMCR = Reg32<0xE000'EDFC>;
// Cache maintenance (write-only operations).
using ICIALLU = Reg32<0xE000'EF50>;
using DCISW = Reg32<0xE000'EF60>;

namespace ccr {
using DIV_0_TRP = Bit<4>;  ///< integer divide by zero raises UsageFault (instead of returning 0)
using UNALIGN_TRP = Bit<3>;
using DC = Bit<16>;  ///< data cache enable
using IC = Bit<17>;  ///< instruction cache enable
}  // namespace ccr
namespace shcsr {
using MEMFAULTENA = Bit<16>;
using BUSFAULTENA = Bit<17>;
using USGFAULTENA = Bit<18>;
}  // namespace shcsr
namespace cpacr {
using CP10 = Field<20, 2>;
using CP11 = Field<22, 2>;
inline constexpr std::uint32_t kFullAccess = 0b11;
}  // namespace cpacr
namespace aircr {
inline constexpr std::uint32_t kVectKey = 0x05FAU << 16;
using SYSRESETREQ = Bit<2>;
}  // namespace aircr
namespace cfsr {
using IACCVIOL = Bit<0>;
using DACCVIOL = Bit<1>;
using MMARVALID = Bit<7>;
using IBUSERR = Bit<8>;
using PRECISERR = Bit<9>;
using IMPRECISERR = Bit<10>;
using BFARVALID = Bit<15>;
using UNDEFINSTR = Bit<16>;
using INVSTATE = Bit<17>;
using INVPC = Bit<18>;
using NOCP = Bit<19>;
using UNALIGNED = Bit<24>;
using DIVBYZERO = Bit<25>;
inline constexpr std::uint32_t kMemManageMask = 0x0000'00FFU;
inline constexpr std::uint32_t kBusFaultMask = 0x0000'FF00U;
inline constexpr std::uint32_t kUsageFaultMask = 0xFFFF'0000U;
}  // namespace cfsr
namespace hfsr {
using VECTTBL = Bit<1>;
using FORCED = Bit<30>;
}  // namespace hfsr
namespace demcr {
using TRCENA = Bit<24>;
}  // namespace demcr

// SysTick.
using SYST_CSR = Reg32<0xE000'E010>;
using SYST_RVR = Reg32<0xE000'E014>;
using SYST_CVR = Reg32<0xE000'E018>;
namespace syst_csr {
using ENABLE = Bit<0>;
using TICKINT = Bit<1>;
using CLKSOURCE = Bit<2>;  ///< 1 = processor clock
using COUNTFLAG = Bit<16>;
}  // namespace syst_csr
inline constexpr std::uint32_t kSysTickMaxReload = 0x00FF'FFFFU;  // 24-bit counter

// Data watchpoint and trace: the cycle counter.
using DWT_CTRL = Reg32<0xE000'1000>;
using DWT_CYCCNT = Reg32<0xE000'1004>;
using DWT_LAR = Reg32<0xE000'1FB0>;  ///< the M7 locks DWT until this key is written
inline constexpr std::uint32_t kDwtUnlockKey = 0xC5AC'CE55U;
namespace dwt_ctrl {
using CYCCNTENA = Bit<0>;
}  // namespace dwt_ctrl

// NVIC.
inline constexpr std::uintptr_t kNvicIser = 0xE000'E100;
inline constexpr std::uintptr_t kNvicIcer = 0xE000'E180;
inline constexpr std::uintptr_t kNvicIcpr = 0xE000'E280;
inline constexpr std::uintptr_t kNvicIpr = 0xE000'E400;

inline void dsb() {
  asm volatile("dsb 0xF" ::: "memory");
}
inline void isb() {
  asm volatile("isb 0xF" ::: "memory");
}
inline void disable_irq() {
  asm volatile("cpsid i" ::: "memory");
}
inline void enable_irq() {
  asm volatile("cpsie i" ::: "memory");
}
/// Masks interrupts and returns the previous PRIMASK, for restore_irq.
inline std::uint32_t save_and_disable_irq() {
  std::uint32_t primask;
  asm volatile("mrs %0, primask\n cpsid i" : "=r"(primask)::"memory");
  return primask;
}
inline void restore_irq(std::uint32_t primask) {
  asm volatile("msr primask, %0" ::"r"(primask) : "memory");
}
inline void wait_for_interrupt() {
  asm volatile("wfi");
}

inline void nvic_enable(unsigned irq, std::uint8_t priority) {
  mmio::Reg8At{kNvicIpr + irq}.write(priority);
  mmio::reg_at(kNvicIcpr, 4U * (irq / 32U)).write(1U << (irq % 32U));
  mmio::reg_at(kNvicIser, 4U * (irq / 32U)).write(1U << (irq % 32U));
}

/// Full access to CP10/CP11. Must run before the first floating-point instruction.
inline void enable_fpu() {
  CPACR::put<cpacr::CP10>(cpacr::kFullAccess);
  CPACR::put<cpacr::CP11>(cpacr::kFullAccess);
  dsb();
  isb();
}

inline void enable_icache() {
  dsb();
  isb();
  ICIALLU::write(0);
  dsb();
  isb();
  CCR::set_bits(ccr::IC::kMask);
  dsb();
  isb();
}

/// Invalidates the L1 data cache by set/way, then enables it. Anything a DMA engine touches must
/// live in uncached memory (DTCM) or be cleaned/invalidated around each transfer.
inline void enable_dcache() {
  CSSELR::write(0);  // level 1 data cache
  dsb();
  const std::uint32_t ccsidr = CCSIDR::read();
  const std::uint32_t sets = ((ccsidr >> 13) & 0x7FFFU) + 1U;
  const std::uint32_t ways = ((ccsidr >> 3) & 0x3FFU) + 1U;
  for (std::uint32_t set = 0; set < sets; ++set) {
    for (std::uint32_t way = 0; way < ways; ++way) {
      // Cortex-M7: 32-byte lines (set at bit 5), 4 ways (way at bit 30).
      DCISW::write((way << 30) | (set << 5));
    }
  }
  dsb();
  CCR::set_bits(ccr::DC::kMask);
  dsb();
  isb();
}

[[noreturn]] inline void system_reset() {
  dsb();
  AIRCR::write(aircr::kVectKey | aircr::SYSRESETREQ::kMask);
  dsb();
  for (;;) {
  }
}

}  // namespace hal::cm7
