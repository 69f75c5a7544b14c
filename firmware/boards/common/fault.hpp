// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fw {

/// Which exception brought us into the fault path. Values are part of the crash-dump format and of
/// the QEMU exit codes (kFaultExitBase + value): do not renumber.
enum class FaultKind : std::uint8_t {
  Nmi = 1,
  HardFault = 2,
  MemManage = 3,
  BusFault = 4,
  UsageFault = 5,
  DivideByZero = 6,   ///< UsageFault with CFSR.DIVBYZERO (DIV_0_TRP is on)
  UnexpectedIrq = 7,  ///< an interrupt with no handler
  StackOverflow = 8,  ///< any fault with the main stack in or below its guard (stack_guard.hpp)
};

/// QEMU exit status for a fault: 100 + FaultKind. 0 = pass, 1 = a check failed.
inline constexpr std::uint32_t kFaultExitBase = 100;

constexpr std::uint32_t fault_exit_code(FaultKind k) {
  return kFaultExitBase + static_cast<std::uint32_t>(k);
}

/// The eight words the core pushes on exception entry (basic frame, no FP state).
struct StackedFrame {
  std::uint32_t r0, r1, r2, r3, r12, lr, pc, xpsr;
};

/// What a board records about a fault. On the Pixhawk 4 it survives the reset in SRAM2.
struct CrashDump {
  static constexpr std::uint32_t kMagic = 0xC0A5'D00EU;  // changes with the layout
  std::uint32_t magic = 0;
  FaultKind kind = FaultKind::HardFault;
  StackedFrame frame{};
  bool frame_read = false;  ///< false: the frame lay in the guard or outside RAM (left at zero)
  std::uint32_t sp = 0;  ///< the faulting context's stack pointer (where its frame is or would be)
  std::uint32_t exc_return = 0;
  std::uint32_t cfsr = 0, hfsr = 0, mmfar = 0, bfar = 0;
  std::uint32_t boots_with_dump = 0;  ///< how many resets left a dump behind (not cleared by reset)
};

/// Refines UsageFault into the cause a user needs to see first.
constexpr FaultKind classify(FaultKind entry, std::uint32_t cfsr) {
  constexpr std::uint32_t kDivByZero = 1U << 25;
  if (entry == FaultKind::UsageFault && (cfsr & kDivByZero) != 0U) return FaultKind::DivideByZero;
  return entry;
}
static_assert(classify(FaultKind::UsageFault, 1U << 25) == FaultKind::DivideByZero);
static_assert(classify(FaultKind::UsageFault, 1U << 16) == FaultKind::UsageFault);

/// Where the main stack may be: the guard [guard_start, stack_bottom) below [stack_bottom, top).
struct StackBounds {
  std::uint32_t guard_start, stack_bottom;
};

/// A stack overflow: the main stack pointer (`on_main_stack`) is in or below the guard (the frame
/// was, or would have been, stacked there: MSTKERR/STKERR), or a data access hit the guard (MMFAR
/// valid with DACCVIOL: a push or a local written below the stack).
constexpr bool is_stack_overflow(bool on_main_stack, std::uint32_t sp, std::uint32_t cfsr,
                                 std::uint32_t mmfar, StackBounds b) {
  constexpr std::uint32_t kDaccViol = 1U << 1;
  constexpr std::uint32_t kMmarValid = 1U << 7;
  if (on_main_stack && sp < b.stack_bottom) return true;
  return (cfsr & (kDaccViol | kMmarValid)) == (kDaccViol | kMmarValid) && mmfar >= b.guard_start &&
         mmfar < b.stack_bottom;
}
static_assert(is_stack_overflow(true, 0x2000'00E0, 1U << 4, 0,
                                {0x2000'0000, 0x2000'0100}));  // MSTKERR
static_assert(is_stack_overflow(false, 0x2000'2000, 0x82, 0x2000'00FC, {0x2000'0000, 0x2000'0100}));
static_assert(!is_stack_overflow(true, 0x2000'2000, 0x82, 0x2000'4000, {0x2000'0000, 0x2000'0100}));
static_assert(!is_stack_overflow(false, 0x2000'00E0, 0, 0,
                                 {0x2000'0000, 0x2000'0100}));  // PSP: not ours

/// One line of text describing the dump, for the console.
template <class Text>
void format_crash_dump(const CrashDump& d, Text& t) {
  if (d.kind == FaultKind::StackOverflow) {
    constexpr std::uint32_t kMstkErr = 1U << 4;  // MMFSR: the exception frame could not be pushed
    constexpr std::uint32_t kMmarValid = 1U << 7;
    t << "FAULT stack overflow: the main stack hit its MPU guard (";
    if ((d.cfsr & kMstkErr) != 0U) t << "MSTKERR, ";
    if ((d.cfsr & kMmarValid) != 0U) {
      t << "access at ";
      t.hex(d.mmfar) << ", ";
    }
    t << "sp=";
    t.hex(d.sp) << ")\n";
  }
  t << "FAULT kind=";
  t.dec(static_cast<unsigned>(d.kind));
  t << " sp=";
  t.hex(d.sp) << (d.frame_read ? "" : " (no readable frame: registers unknown)") << " pc=";
  t.hex(d.frame.pc) << " lr=";
  t.hex(d.frame.lr) << " xpsr=";
  t.hex(d.frame.xpsr) << " r0=";
  t.hex(d.frame.r0) << " r1=";
  t.hex(d.frame.r1) << " r2=";
  t.hex(d.frame.r2) << " r3=";
  t.hex(d.frame.r3) << " r12=";
  t.hex(d.frame.r12) << " exc_return=";
  t.hex(d.exc_return) << " cfsr=";
  t.hex(d.cfsr) << " hfsr=";
  t.hex(d.hfsr) << " mmfar=";
  t.hex(d.mmfar) << " bfar=";
  t.hex(d.bfar) << "\n";
}

/// Fills a dump from the stacked frame and the fault status registers (the frame only when it lies
/// in readable RAM: not in the stack guard, where a failed stacking leaves the stack pointer).
CrashDump capture_crash_dump(const StackedFrame* frame, std::uint32_t exc_return,
                             std::uint32_t kind);

}  // namespace fw

/// Implemented by each board: records/prints the fault, then resets or stops. Called from the naked
/// fault entries (fault_entry.cpp) on the fault stack, with the faulting context's stack pointer
/// (its stacked frame, if stacking succeeded) and EXC_RETURN.
extern "C" [[noreturn]] void fw_on_fault(const fw::StackedFrame* frame, std::uint32_t exc_return,
                                         std::uint32_t kind);
