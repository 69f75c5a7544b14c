// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "hal/console.hpp"
#include "hal/cortex_m7/mmio.hpp"
#include "hal/serial_port.hpp"
#include "hal/stm32f7/gpio.hpp"
#include "hal/stm32f7/ring_buffer.hpp"

namespace hal::stm32f7 {

/// Where a USART is and how it is wired: board data (firmware/boards/pixhawk4/pixhawk4_pins.hpp).
struct UsartConfig {
  std::uintptr_t base;
  unsigned irq;
  std::uintptr_t enable_register;  ///< RCC APBxENR holding the clock enable
  std::uint32_t enable_mask;
  gpio::AltPin tx;
  gpio::AltPin rx;
};

/// Interrupt-driven USART: RXNE pushes into the receive ring, TXE drains the transmit ring.
/// hal::SerialPort (non-blocking) and hal::Console (drops what does not fit; counted).
/// Receive overruns, framing/noise errors and full-ring drops are all counted in dropped().
/// The wiring is a template argument, so a port object is all zeros and lives in .bss.
template <const UsartConfig& Config, std::size_t RxSize, std::size_t TxSize>
class UsartPort {
 public:
  static constexpr const UsartConfig& kConfig = Config;

  /// `brr` from usart::brr<clock, baud>() (compile-time checked). `irq_priority`: NVIC byte.
  void start(std::uint32_t brr, std::uint8_t irq_priority);

  std::size_t write(std::span<const std::uint8_t> out);
  std::size_t read(std::span<std::uint8_t> in);
  std::uint32_t dropped() const { return dropped_; }
  void write(std::string_view s) {
    const std::size_t n =
        write(std::span{reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
    if (n < s.size()) console_dropped_ += static_cast<std::uint32_t>(s.size() - n);
  }
  std::uint32_t console_dropped() const { return console_dropped_; }

  /// From the USART's interrupt handler only.
  void on_interrupt();

 private:
  static constexpr mmio::Reg32At reg(std::uintptr_t offset) {
    return mmio::reg_at(kConfig.base, offset);
  }
  RingBuffer<RxSize> rx_;
  RingBuffer<TxSize> tx_;
  volatile std::uint32_t dropped_ = 0;
  std::uint32_t console_dropped_ = 0;
};

}  // namespace hal::stm32f7

#include "hal/stm32f7/usart_port_impl.hpp"
