// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/stack_guard.hpp"
#include "firmware/boards/common/stack_watermark.hpp"
#include "hal/cortex_m7/cortex_m7.hpp"

namespace fw {

/// What differs between the Cortex-M7 boards at start-up.
struct StartupPolicy {
  bool enable_dcache = true;  ///< STM32F765: yes (DMA buffers stay in uncached DTCM)
};

/// The reset sequence, in this order and for these reasons:
///  1. FPU on (CPACR CP10/CP11): the compiler may use FP registers anywhere (hard-float ABI),
///     and in QEMU an FP instruction before this is a NOCP UsageFault and then a lock-up.
///  2. Copy .data from flash, zero .bss (DTCM) and .sram_bss (SRAM1), paint the unused stack
///     (stack_watermark.hpp). No C environment before
///     this: no globals, no library calls (the loops below are volatile so that the compiler does
///     not turn them into memcpy/memset calls).
///  3. VTOR = our vector table: behind the PX4 bootloader the table is at 0x08008000, not 0.
///  4. Configurable faults on (MemManage, BusFault, UsageFault get their own handlers instead of
///     all escalating to HardFault), DIV_0_TRP so an integer divide by zero faults instead of
///     giving 0.
///  5. MPU on: the stack guard (stack_guard.hpp), a no-access region below the main stack, so an
///     overflow is a MemManage fault the handler reports instead of a write over memory; the
///     privileged default map everywhere else. After step 4, so the fault has its own handler.
///  6. I-cache on, then D-cache (F7 only).
///  7. Static constructors (.preinit_array, .init_array).
///  8. main(); if it returns, the board's `on_exit`.
template <StartupPolicy Policy>
[[noreturn]] inline void startup(int (*main_fn)(), void (*on_exit)(int)) {
  hal::cm7::enable_fpu();

  const volatile std::uint32_t* src = __data_load;
  for (volatile std::uint32_t* dst = __data_start; dst < __data_end;) *dst++ = *src++;
  for (volatile std::uint32_t* p = __bss_start; p < __bss_end;) *p++ = 0U;
  for (volatile std::uint32_t* p = __sram_bss_start; p < __sram_bss_end;) *p++ = 0U;
  {
    // Paint the unused stack for the high-water mark, leaving 256 bytes below our own frame.
    std::uintptr_t sp = 0;
    asm volatile("mov %0, sp" : "=r"(sp));
    paint_stack(reinterpret_cast<const volatile std::uint32_t*>(sp - 256U));
  }

  hal::cm7::VTOR::write(reinterpret_cast<std::uintptr_t>(__vectors_start));
  hal::cm7::dsb();

  hal::cm7::SHCSR::set_bits(hal::cm7::shcsr::MEMFAULTENA::kMask |
                            hal::cm7::shcsr::BUSFAULTENA::kMask |
                            hal::cm7::shcsr::USGFAULTENA::kMask);
  hal::cm7::CCR::set_bits(hal::cm7::ccr::DIV_0_TRP::kMask);
  enable_stack_guard();

  hal::cm7::enable_icache();
  if constexpr (Policy.enable_dcache) hal::cm7::enable_dcache();

  for (InitFunction* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();

  on_exit(main_fn());
  for (;;) {
  }
}

}  // namespace fw
