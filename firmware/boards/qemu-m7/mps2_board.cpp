// SPDX-License-Identifier: MIT
#include "firmware/boards/qemu-m7/mps2_board.hpp"

#include <array>
#include <charconv>
#include <string_view>

#include "firmware/boards/common/fault.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/common/text_buffer.hpp"
#include "hal/mps2/an500_memory_map.hpp"
#include "hal/mps2/semihosting.hpp"
#include "hal/stm32f7/cortex_m7.hpp"

namespace fw {
namespace {

constinit hal::mps2::SysTickClock g_systick;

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

hal::mps2::SysTickClock& Mps2An500Board::clock_instance() { return g_systick; }

std::string_view Mps2An500Board::option(std::string_view key) const {
  return find_option({cmdline_.data(), cmdline_length_}, key);
}

Mps2An500Board::Mps2An500Board() : uart0_{hal::mps2::an500::kUart0} {
  g_systick.start();
  kCostCounter.start();
  uart0_.start(hal::mps2::an500::kCpuClockHz / 115200U);

  cmdline_length_ = hal::mps2::semihosting::command_line(cmdline_);
  active_ = this;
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

extern "C" void SysTick_Handler() { fw::g_systick.on_tick(); }

extern "C" void fw_board_exit(int status) { hal::mps2::semihosting::exit(static_cast<std::uint32_t>(status)); }

extern "C" void fw_on_fault(const fw::StackedFrame* frame, std::uint32_t exc_return, std::uint32_t kind) {
  const fw::CrashDump dump = fw::capture_crash_dump(frame, exc_return, kind);
  fw::TextBuffer<400> text;
  fw::format_crash_dump(dump, text);
  hal::mps2::semihosting::write(text.view());
  hal::mps2::semihosting::exit(fw::fault_exit_code(dump.kind));
}
