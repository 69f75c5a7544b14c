// SPDX-License-Identifier: MIT
// Fault exception entries. Naked, so nothing touches the stack before we know which stack holds the
// faulting frame (EXC_RETURN bit 2: 0 = MSP, 1 = PSP); then each moves SP to the fault stack
// (sections.ld), because the main stack may be the one that overflowed into its guard, where any
// push would fault again and lock the core up. The handlers never return, so the old stack pointer
// is not needed afterwards. Each passes its own FaultKind.
#include <cstdint>

#include "firmware/boards/common/fault.hpp"
#include "firmware/boards/common/linker_symbols.hpp"
#include "hal/cortex_m7/cortex_m7.hpp"

#define FW_FAULT_ENTRY(name, kind_literal)       \
  extern "C" [[gnu::naked]] void name() {        \
    asm volatile(                                \
        "tst lr, #4\n"                           \
        "ite eq\n"                               \
        "mrseq r0, msp\n"                        \
        "mrsne r0, psp\n"                        \
        "mov r1, lr\n"                           \
        "movs r2, #" #kind_literal               \
        "\n"                                     \
        "movw r3, #:lower16:__fault_stack_top\n" \
        "movt r3, #:upper16:__fault_stack_top\n" \
        "mov sp, r3\n"                           \
        "b fw_on_fault\n");                      \
  }

// Literals must match fw::FaultKind (checked below).
FW_FAULT_ENTRY(NMI_Handler, 1)
FW_FAULT_ENTRY(HardFault_Handler, 2)
FW_FAULT_ENTRY(MemManage_Handler, 3)
FW_FAULT_ENTRY(BusFault_Handler, 4)
FW_FAULT_ENTRY(UsageFault_Handler, 5)
FW_FAULT_ENTRY(Default_Handler, 7)

static_assert(static_cast<int>(fw::FaultKind::Nmi) == 1);
static_assert(static_cast<int>(fw::FaultKind::HardFault) == 2);
static_assert(static_cast<int>(fw::FaultKind::MemManage) == 3);
static_assert(static_cast<int>(fw::FaultKind::BusFault) == 4);
static_assert(static_cast<int>(fw::FaultKind::UsageFault) == 5);
static_assert(static_cast<int>(fw::FaultKind::UnexpectedIrq) == 7);

namespace fw {

CrashDump capture_crash_dump(const StackedFrame* frame, std::uint32_t exc_return,
                             std::uint32_t kind) {
  CrashDump d;
  d.magic = CrashDump::kMagic;
  d.cfsr = hal::cm7::CFSR::read();
  d.hfsr = hal::cm7::HFSR::read();
  d.mmfar = hal::cm7::MMFAR::read();
  d.bfar = hal::cm7::BFAR::read();
  d.kind = classify(static_cast<FaultKind>(kind), d.cfsr);
  d.exc_return = exc_return;
  const auto p = reinterpret_cast<std::uintptr_t>(frame);
  d.sp = static_cast<std::uint32_t>(p);
  const StackBounds bounds{
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_guard_start)),
      static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_bottom))};
  const bool on_main_stack = (exc_return & 4U) == 0U;
  if (kind != static_cast<std::uint32_t>(FaultKind::Nmi) &&
      is_stack_overflow(on_main_stack, d.sp, d.cfsr, d.mmfar, bounds)) {
    d.kind = FaultKind::StackOverflow;
  }
  // A stack overflow leaves the frame pointer in the guard (no access: reading it would fault
  // again) or outside RAM: read the frame only above the guard.
  const auto lo = static_cast<std::uintptr_t>(bounds.stack_bottom);
  const auto hi = reinterpret_cast<std::uintptr_t>(__fw_ram_end);
  if (p % 4U == 0U && p >= lo && p + sizeof(StackedFrame) <= hi) {
    d.frame = *frame;
    d.frame_read = true;
  }
  return d;
}

}  // namespace fw
