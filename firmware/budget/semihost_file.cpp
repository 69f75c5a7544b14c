// SPDX-License-Identifier: MIT
#include "firmware/budget/semihost_file.hpp"

#include "hal/mps2/semihosting.hpp"

namespace fw {
namespace {

namespace sh = hal::mps2::semihosting;
// Semihosting operation numbers (ARM "Semihosting for AArch32 and AArch64", 2.0).
constexpr auto kSysOpen = static_cast<sh::Op>(0x01);
constexpr auto kSysClose = static_cast<sh::Op>(0x02);
constexpr auto kSysRead = static_cast<sh::Op>(0x06);
constexpr std::uint32_t kModeReadBinary = 1;  // fopen "rb"

}  // namespace

bool SemihostFile::open(const char* path, std::size_t length) {
  close();
  const std::uint32_t block[3] = {reinterpret_cast<std::uintptr_t>(path), kModeReadBinary,
                                  static_cast<std::uint32_t>(length)};
  handle_ = sh::call(kSysOpen, block);
  return handle_ >= 0;
}

bool SemihostFile::read_exact(std::span<std::uint8_t> out) {
  if (handle_ < 0) return false;
  const std::uint32_t block[3] = {static_cast<std::uint32_t>(handle_),
                                  reinterpret_cast<std::uintptr_t>(out.data()),
                                  static_cast<std::uint32_t>(out.size())};
  // SYS_READ returns the number of bytes NOT read.
  return sh::call(kSysRead, block) == 0;
}

void SemihostFile::close() {
  if (handle_ < 0) return;
  const std::uint32_t block[1] = {static_cast<std::uint32_t>(handle_)};
  (void)sh::call(kSysClose, block);
  handle_ = -1;
}

}  // namespace fw
