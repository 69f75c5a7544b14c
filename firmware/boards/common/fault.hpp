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
  DivideByZero = 6,  ///< UsageFault with CFSR.DIVBYZERO (DIV_0_TRP is on)
  UnexpectedIrq = 7,  ///< an interrupt with no handler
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
  static constexpr std::uint32_t kMagic = 0xC0A5'D00DU;
  std::uint32_t magic = 0;
  FaultKind kind = FaultKind::HardFault;
  StackedFrame frame{};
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

/// One line of text describing the dump, for the console.
template <class Text>
void format_crash_dump(const CrashDump& d, Text& t) {
  t << "FAULT kind=" ;
  t.dec(static_cast<unsigned>(d.kind));
  t << " pc=";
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

/// Fills a dump from the stacked frame and the fault status registers.
CrashDump capture_crash_dump(const StackedFrame* frame, std::uint32_t exc_return, std::uint32_t kind);

}  // namespace fw

/// Implemented by each board: records/prints the fault. Called from the naked fault entries with the
/// stacked frame of the faulting context and EXC_RETURN.
extern "C" [[noreturn]] void fw_on_fault(const fw::StackedFrame* frame, std::uint32_t exc_return,
                                         std::uint32_t kind);
