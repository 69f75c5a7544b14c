// SPDX-License-Identifier: MIT
// Fault image for QEMU: `-append "fault=<kind>"` triggers one fault, and the fault handler must
// exit with 100 + fw::FaultKind. Kinds: div0, undef, bus, hard (a fault inside a fault handler's
// priority: forced escalation by disabling UsageFault), stack (recursion until the main stack
// runs into its MPU guard: 108, stack overflow), none (exit 0).
#include <array>
#include <cstdint>
#include <string_view>

#include "firmware/boards/common/app_main.hpp"
#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/mps2/semihosting.hpp"

namespace {

volatile std::uint32_t g_divisor = 0;
volatile std::uint32_t g_depth_limit = 0xFFFF'FFFFU;  // never reached: the stack ends first

// 64 bytes of locals per call, used after the recursive call so that it is no tail call.
[[gnu::noinline]] std::uint32_t recurse(std::uint32_t depth) {
  volatile std::uint32_t locals[16];
  locals[0] = depth;
  if (depth == g_depth_limit) return depth;
  return recurse(depth + 1U) + locals[0];
}

std::string_view fault_option(std::string_view cmdline) {
  constexpr std::string_view kKey = "fault=";
  const std::size_t at = cmdline.find(kKey);
  if (at == std::string_view::npos) return {};
  std::string_view v = cmdline.substr(at + kKey.size());
  return v.substr(0, v.find(' '));
}

}  // namespace

int fw::app_main() {
  std::array<char, 256> cmdline{};
  const std::size_t n = hal::mps2::semihosting::command_line(cmdline);
  const std::string_view kind = fault_option({cmdline.data(), n});
  if (kind == "div0") {
    volatile std::uint32_t q = 10U / g_divisor;  // UDIV by zero traps: DIV_0_TRP
    return static_cast<int>(q);
  }
  if (kind == "undef") {
    asm volatile(".short 0xde00");  // permanently undefined Thumb encoding (UDF #0)
    return 0;
  }
  if (kind == "bus") {
    // Nothing is mapped at 0x5000'0000 on the AN500: a precise BusFault.
    volatile std::uint32_t v = *reinterpret_cast<volatile std::uint32_t*>(0x5000'0000U);
    return static_cast<int>(v);
  }
  if (kind == "hard") {
    // With UsageFault disabled, the same undefined instruction escalates to HardFault (FORCED).
    hal::cm7::SHCSR::clear_bits(hal::cm7::shcsr::USGFAULTENA::kMask);
    asm volatile(".short 0xde00");
    return 0;
  }
  if (kind == "stack") return static_cast<int>(recurse(0));
  if (kind == "none") return 0;
  hal::mps2::semihosting::write(
      "faulttest: give -append \"fault=div0|undef|bus|hard|stack|none\"\n");
  return 2;
}
