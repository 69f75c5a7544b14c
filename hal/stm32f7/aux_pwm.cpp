// SPDX-License-Identifier: MIT
#include "hal/stm32f7/aux_pwm.hpp"

#include <algorithm>

#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/stm32f7/tim.hpp"

namespace hal::stm32f7 {
namespace {
constexpr mmio::Reg32At reg(std::uintptr_t base, std::uintptr_t offset) {
  return mmio::reg_at(base, offset);
}
}  // namespace

bool AuxPwm::start(std::uint32_t rate_hz, std::uint16_t initial_us) {
  if (rate_hz < kMinRateHz || rate_hz > kMaxRateHz) return false;
  pending_.fill(std::clamp(initial_us, kMinUs, kMaxUs));
  for (const PwmTimer& t : timers_) {
    mmio::Reg32At{t.enable_register}.set_bits(t.enable_mask);
  }
  hal::cm7::dsb();
  for (const PwmTimer& t : timers_) {
    reg(t.base, tim::kCr1).write(tim::cr1::ARPE::kMask);
    reg(t.base, tim::kPsc).write(t.clock_hz / kTickHz - 1U);
    reg(t.base, tim::kArr).write(kTickHz / rate_hz - 1U);
  }
  for (std::size_t i = 0; i < kChannels; ++i) {
    const PwmChannel& c = channels_[i];
    const std::uintptr_t base = timers_[c.timer].base;
    const std::uintptr_t ccmr = c.channel <= 2U ? tim::kCcmr1 : tim::kCcmr2;
    reg(base, ccmr).modify(tim::ccmr_mask(c.channel), tim::ccmr_pwm1(c.channel));
    reg(base, tim::kCcr1 + 4U * (c.channel - 1U)).write(pending_[i]);
    reg(base, tim::kCcer).set_bits(tim::ccer_enable(c.channel));
    gpio::configure_alternate(c.pin);
  }
  for (const PwmTimer& t : timers_) {
    reg(t.base, tim::kEgr).write(tim::egr::UG::kMask);  // load PSC, ARR and the compare values now
    if (t.advanced) reg(t.base, tim::kBdtr).write(tim::bdtr::MOE::kMask);
    reg(t.base, tim::kCr1).write(tim::cr1::ARPE::kMask | tim::cr1::CEN::kMask);
  }
  started_ = true;
  return true;
}

void AuxPwm::set_pulse_us(std::size_t channel, std::uint16_t pulse_us) {
  if (channel >= kChannels) {
    ++rejected_;
    return;
  }
  pending_[channel] = std::clamp(pulse_us, kMinUs, kMaxUs);
}

void AuxPwm::commit() {
  if (!started_) return;
  for (const PwmTimer& t : timers_) reg(t.base, tim::kCr1).set_bits(tim::cr1::UDIS::kMask);
  for (std::size_t i = 0; i < kChannels; ++i) {
    const PwmChannel& c = channels_[i];
    reg(timers_[c.timer].base, tim::kCcr1 + 4U * (c.channel - 1U)).write(pending_[i]);
  }
  for (const PwmTimer& t : timers_) reg(t.base, tim::kCr1).clear_bits(tim::cr1::UDIS::kMask);
}

}  // namespace hal::stm32f7
