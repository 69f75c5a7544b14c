// SPDX-License-Identifier: MIT
#pragma once
// Template definitions of UsartPort (included by usart_port.hpp).
#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/stm32f7/usart.hpp"

namespace hal::stm32f7 {

template <const UsartConfig& C, std::size_t R, std::size_t T>
void UsartPort<C, R, T>::start(std::uint32_t brr, std::uint8_t irq_priority) {
  mmio::Reg32At{kConfig.enable_register}.set_bits(kConfig.enable_mask);
  hal::cm7::dsb();
  gpio::configure_alternate(kConfig.tx);
  gpio::configure_alternate(kConfig.rx, gpio::Pull::Up);  // idle high if the cable is absent
  reg(usart::kCr1).write(0);
  reg(usart::kBrr).write(brr);
  reg(usart::kCr3).write(usart::cr3::EIE::kMask);
  reg(usart::kCr1)
      .write(usart::cr1::UE::kMask | usart::cr1::RE::kMask | usart::cr1::TE::kMask |
             usart::cr1::RXNEIE::kMask);
  hal::cm7::nvic_enable(kConfig.irq, irq_priority);
}

template <const UsartConfig& C, std::size_t R, std::size_t T>
std::size_t UsartPort<C, R, T>::write(std::span<const std::uint8_t> out) {
  std::size_t n = 0;
  while (n < out.size() && tx_.push(out[n])) ++n;
  if (n > 0U) {
    // Enabling TXEIE is a read-modify-write the handler also does: mask the interrupt around it.
    const std::uint32_t primask = hal::cm7::save_and_disable_irq();
    reg(usart::kCr1).set_bits(usart::cr1::TXEIE::kMask);
    hal::cm7::restore_irq(primask);
  }
  return n;
}

template <const UsartConfig& C, std::size_t R, std::size_t T>
std::size_t UsartPort<C, R, T>::read(std::span<std::uint8_t> in) {
  std::size_t n = 0;
  while (n < in.size() && rx_.pop(in[n])) ++n;
  return n;
}

template <const UsartConfig& C, std::size_t R, std::size_t T>
void UsartPort<C, R, T>::on_interrupt() {
  const std::uint32_t isr = reg(usart::kIsr).read();
  constexpr std::uint32_t kErrors = usart::isr::ORE::kMask | usart::isr::FE::kMask |
                                    usart::isr::NF::kMask | usart::isr::PE::kMask;
  if ((isr & kErrors) != 0U) {
    dropped_ = dropped_ + 1U;
    reg(usart::kIcr).write(usart::icr::kClearErrors);
  }
  if ((isr & usart::isr::RXNE::kMask) != 0U) {
    const auto b = static_cast<std::uint8_t>(reg(usart::kRdr).read());  // reading clears RXNE
    if (!rx_.push(b)) dropped_ = dropped_ + 1U;
  }
  if ((isr & usart::isr::TXE::kMask) != 0U &&
      (reg(usart::kCr1).read() & usart::cr1::TXEIE::kMask) != 0U) {
    std::uint8_t b = 0;
    if (tx_.pop(b)) {
      reg(usart::kTdr).write(b);
    } else {
      reg(usart::kCr1).clear_bits(usart::cr1::TXEIE::kMask);
    }
  }
}

}  // namespace hal::stm32f7
