// SPDX-License-Identifier: MIT
#include "hal/mps2/semihosting.hpp"

#include <algorithm>
#include <array>

namespace hal::mps2::semihosting {

std::int32_t call(Op op, const void* arg) {
  register std::uint32_t r0 asm("r0") = static_cast<std::uint32_t>(op);
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return static_cast<std::int32_t>(r0);
}

void write(std::string_view text) {
  // SYS_WRITE0 takes a NUL-terminated string: copy through a small stack buffer.
  std::array<char, 65> chunk{};
  while (!text.empty()) {
    const std::size_t n = std::min(text.size(), chunk.size() - 1);
    std::copy_n(text.data(), n, chunk.data());
    chunk[n] = '\0';
    call(Op::Write0, chunk.data());
    text.remove_prefix(n);
  }
}

void exit(std::uint32_t code) {
  constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;
  const std::array<std::uint32_t, 2> block{kAdpStoppedApplicationExit, code};
  call(Op::ExitExtended, block.data());
  for (;;) {  // not reached under QEMU; a debugger may resume
  }
}

std::size_t command_line(std::span<char> out) {
  if (out.size() < 2) return 0;
  struct Block {
    char* buffer;
    std::uint32_t length;
  } block{out.data(), static_cast<std::uint32_t>(out.size() - 1)};
  if (call(Op::GetCmdline, &block) != 0) return 0;
  const std::size_t n = std::min<std::size_t>(block.length, out.size() - 1);
  out[n] = '\0';
  return n;
}

}  // namespace hal::mps2::semihosting
