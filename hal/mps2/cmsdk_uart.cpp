// SPDX-License-Identifier: MIT
#include "hal/mps2/cmsdk_uart.hpp"

namespace hal::mps2 {
namespace {
// Register offsets and bits (Arm CoreLink SDK APB UART).
constexpr std::uintptr_t kData = 0x00;
constexpr std::uintptr_t kState = 0x04;
constexpr std::uintptr_t kCtrl = 0x08;
constexpr std::uintptr_t kBaudDiv = 0x10;
constexpr std::uint32_t kStateTxFull = 1U << 0;
constexpr std::uint32_t kStateRxFull = 1U << 1;
constexpr std::uint32_t kStateRxOverrun = 1U << 3;
constexpr std::uint32_t kCtrlTxEn = 1U << 0;
constexpr std::uint32_t kCtrlRxEn = 1U << 1;
constexpr std::uint32_t kMinBaudDiv = 16;
}  // namespace

bool CmsdkUart::start(std::uint32_t bauddiv) {
  if (bauddiv < kMinBaudDiv) return false;
  reg(kBaudDiv).write(bauddiv);
  reg(kCtrl).write(kCtrlTxEn | kCtrlRxEn);
  return true;
}

std::size_t CmsdkUart::write(std::span<const std::uint8_t> out) {
  std::size_t n = 0;
  while (n < out.size() && (reg(kState).read() & kStateTxFull) == 0U) {
    reg(kData).write(out[n++]);
  }
  return n;
}

void CmsdkUart::write(std::string_view s) {
  write(std::span{reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
}

std::size_t CmsdkUart::read(std::span<std::uint8_t> in) {
  std::size_t n = 0;
  while (n < in.size()) {
    const std::uint32_t state = reg(kState).read();
    if ((state & kStateRxOverrun) != 0U) {
      ++dropped_;
      reg(kState).write(kStateRxOverrun);  // write-one-to-clear
    }
    if ((state & kStateRxFull) == 0U) break;
    in[n++] = static_cast<std::uint8_t>(reg(kData).read());
  }
  return n;
}

}  // namespace hal::mps2
