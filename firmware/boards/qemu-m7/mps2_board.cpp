// SPDX-License-Identifier: MIT
#include "firmware/boards/qemu-m7/mps2_board.hpp"

#include <array>
#include <charconv>
#include <string_view>

#include "firmware/boards/common/fault.hpp"
#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/text/text_buffer.hpp"
#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/mps2/an500_memory_map.hpp"
#include "hal/mps2/semihosting.hpp"

namespace fw {
namespace {

constinit hal::mps2::SysTickClock g_systick;

// QEMU 7.2's mps2-an500 resets every device on a watchdog reset (its registers read as after power-
// on) but not RAM, and QEMU zeroes RAM only when it starts (measured, firmware/boards/README.md).
// So the reset cause lives here, in SRAM2 (.noinit, untouched by start-up): whoever causes a reset
// writes it first (the watchdog's warning NMI), and each boot reads it and leaves Unknown behind
// for a reset nobody recorded. No record (no magic): the first boot since QEMU started.
struct ResetRecord {
  static constexpr std::uint32_t kMagic = 0x5245'5345U;  // "RESE"
  std::uint32_t magic;
  hal::ResetCause cause;
  std::uint32_t pc;     ///< watchdog: where the main loop hung
  std::uint32_t boots;  ///< boots since QEMU started
};
union NoInitResetRecord {  // a union: no initialiser, the contents are what the last run left
  constexpr NoInitResetRecord() {}
  ResetRecord r;
};
FW_NOINIT NoInitResetRecord g_reset;

hal::ResetCause take_reset_cause(std::uint32_t& pc, std::uint32_t& boots) {
  ResetRecord& r = g_reset.r;
  const bool recorded = r.magic == ResetRecord::kMagic;
  const hal::ResetCause cause = recorded ? r.cause : hal::ResetCause::PowerOn;
  pc = recorded ? r.pc : 0U;
  boots = (recorded ? r.boots : 0U) + 1U;
  r = {ResetRecord::kMagic, hal::ResetCause::Unknown, 0U, boots};
  return cause;
}

// Value of `key=` in a space-separated command line, or empty.
std::string_view find_option(std::string_view cmdline, std::string_view key) {
  while (!cmdline.empty()) {
    const std::size_t end = cmdline.find(' ');
    const std::string_view word = cmdline.substr(0, end);
    if (word.size() > key.size() && word.substr(0, key.size()) == key && word[key.size()] == '=') {
      return word.substr(key.size() + 1);
    }
    if (end == std::string_view::npos) break;
    cmdline.remove_prefix(end + 1);
  }
  return {};
}

}  // namespace

hal::mps2::SysTickClock& Mps2An500Board::clock_instance() {
  return g_systick;
}

std::string_view Mps2An500Board::option(std::string_view key) const {
  return find_option({cmdline_.data(), cmdline_length_}, key);
}

Mps2An500Board::Mps2An500Board() : uart0_{hal::mps2::an500::kUart0} {
  g_systick.start();
  kCostCounter.start();
  uart0_.start(hal::mps2::an500::kCpuClockHz / 115200U);

  cmdline_length_ = hal::mps2::semihosting::command_line(cmdline_);
  active_ = this;
  std::uint32_t pc = 0;
  std::uint32_t boots = 0;
  reset_cause_ = take_reset_cause(pc, boots);
  {
    TextBuffer<128> line;
    line << kName << ": reset cause: " << hal::to_string(reset_cause_);
    if (reset_cause_ == hal::ResetCause::Watchdog) {
      line << " (the main loop hung at pc=";
      line.hex(pc) << ")";
    }
    line << ", boot ";
    line.dec(boots) << "\n";
    console_.write(line.view());
  }
  const std::string_view loops = option("loops");
  if (!loops.empty()) {
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(loops.data(), loops.data() + loops.size(), value);
    if (ec != std::errc{} || end != loops.data() + loops.size()) {
      console_.write("mps2-an500: bad option loops=");
      console_.write(loops);
      console_.write(" (expected a non-negative integer); exiting\n");
      hal::mps2::semihosting::exit(2);
    }
    max_loops_ = value;
  }
}

void Mps2An500Board::idle_until_us(std::uint64_t t_us) {
  // With -icount sleep=off, WFI jumps virtual time to the next SysTick at once.
  while (g_systick.now_us() < t_us) hal::cm7::wait_for_interrupt();
}

}  // namespace fw

extern "C" void SysTick_Handler() {
  fw::g_systick.on_tick();
}

extern "C" void fw_board_exit(int status) {
  hal::mps2::semihosting::exit(static_cast<std::uint32_t>(status));
}

extern "C" void fw_on_fault(const fw::StackedFrame* frame, std::uint32_t exc_return,
                            std::uint32_t kind) {
  const fw::CrashDump dump = fw::capture_crash_dump(frame, exc_return, kind);
  if (dump.kind == fw::FaultKind::Nmi && fw::Mps2An500Board::Watchdog::expired_once()) {
    // The watchdog's first expiry (QEMU wires its interrupt to the NMI): the loop has not kicked
    // for half the timeout. Record the cause and where the loop was, then wait for the reset at
    // the second expiry: the hardware reset, not this handler, is what the test relies on.
    fw::g_reset.r = {fw::ResetRecord::kMagic, hal::ResetCause::Watchdog, dump.frame.pc,
                     fw::g_reset.r.boots};
    fw::TextBuffer<160> text;
    text << "mps2-an500: watchdog expired once: the main loop stopped kicking at pc=";
    text.hex(dump.frame.pc) << "; reset at the second expiry\n";
    hal::mps2::semihosting::write(text.view());
    // Nothing preempts the NMI, so WFI sleeps until the reset (QEMU skips the virtual time).
    for (;;) hal::cm7::wait_for_interrupt();
  }
  fw::TextBuffer<512> text;
  fw::format_crash_dump(dump, text);
  hal::mps2::semihosting::write(text.view());
  hal::mps2::semihosting::exit(fw::fault_exit_code(dump.kind));
}
