// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "hal/console.hpp"
#include "hal/cortex_m7/mmio.hpp"
#include "hal/serial_port.hpp"

namespace hal::mps2 {

/// Arm CMSDK APB UART (used for MAVLink on the QEMU board; QEMU routes it to -serial).
/// Polled, non-blocking. Why no interrupt ring buffer here: QEMU back-pressures the character
/// backend while RXFULL is set, so a polled receiver loses nothing; overruns are still counted.
class CmsdkUart {
 public:
  explicit constexpr CmsdkUart(std::uintptr_t base) : base_(base) {}

  /// `bauddiv` = peripheral clock / baud, at least 16 (CMSDK rule; QEMU ignores the rate).
  bool start(std::uint32_t bauddiv);

  std::size_t write(std::span<const std::uint8_t> out);
  std::size_t read(std::span<std::uint8_t> in);
  std::uint32_t dropped() const { return dropped_; }
  void write(std::string_view s);

 private:
  mmio::Reg32At reg(std::uintptr_t offset) const { return mmio::reg_at(base_, offset); }
  std::uintptr_t base_;
  std::uint32_t dropped_ = 0;
};
static_assert(hal::SerialPort<CmsdkUart>);
static_assert(hal::Console<CmsdkUart>);

}  // namespace hal::mps2
