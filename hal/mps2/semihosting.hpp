// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

/// ARM semihosting (the debugger or QEMU with -semihosting-config enable=on services `bkpt 0xAB`).
/// Only for the QEMU board: on hardware without a debugger the breakpoint would fault.
namespace hal::mps2::semihosting {

enum class Op : std::uint32_t {
  WriteC = 0x03,
  Write0 = 0x04,
  GetCmdline = 0x15,
  Exit = 0x18,
  ExitExtended = 0x20,
};

/// Raw call: r0 = operation, r1 = argument block; returns r0.
std::int32_t call(Op op, const void* arg);

/// Writes the text to the host's stdout.
void write(std::string_view text);

/// Ends the emulation with `code` as QEMU's exit status (SYS_EXIT_EXTENDED, so codes other than 0
/// survive).
[[noreturn]] void exit(std::uint32_t code);

/// Copies QEMU's -append string into `out` (NUL-terminated); returns its length, 0 when absent.
std::size_t command_line(std::span<char> out);

}  // namespace hal::mps2::semihosting
