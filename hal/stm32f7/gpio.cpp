// SPDX-License-Identifier: MIT
#include "hal/stm32f7/gpio.hpp"

#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/stm32f7/rcc.hpp"

namespace hal::stm32f7::gpio {
namespace {
mmio::Reg32At reg(Port port, std::uintptr_t offset) {
  return mmio::reg_at(port_base(port), offset);
}
/// The two bits of `pin` in a 2-bit-per-pin register (MODER, OSPEEDR, PUPDR).
void put2(mmio::Reg32At r, unsigned pin, std::uint32_t v) {
  r.modify(0b11U << (2U * pin), v << (2U * pin));
}
}  // namespace

void configure_alternate(AltPin p, Pull pull) {
  const unsigned n = p.pin.number;
  rcc::AHB1ENR::set_bits(1U << static_cast<unsigned>(p.pin.port));
  hal::cm7::dsb();  // the clock must be running before the port's registers are written
  const unsigned shift = 4U * (n % 8U);
  reg(p.pin.port, n < 8U ? kAfrl : kAfrh)
      .modify(0xFU << shift, static_cast<std::uint32_t>(p.af) << shift);
  reg(p.pin.port, kOtyper).clear_bits(1U << n);
  put2(reg(p.pin.port, kOspeedr), n, 0b10U);  // high speed
  put2(reg(p.pin.port, kPupdr), n, static_cast<std::uint32_t>(pull));
  put2(reg(p.pin.port, kModer), n, 0b10U);  // alternate function, last: no glitch in between
}

}  // namespace hal::stm32f7::gpio
