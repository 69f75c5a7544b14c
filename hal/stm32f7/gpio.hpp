// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"

/// STM32F76x GPIO (RM0410 section 6.4): pins as constexpr data, configured for alternate functions.
namespace hal::stm32f7::gpio {

enum class Port : std::uint8_t { A, B, C, D, E, F, G, H, I, J, K };

struct Pin {
  Port port;
  std::uint8_t number;  ///< 0..15
};

/// A pin and the alternate function (AF0..AF15) that connects it to a peripheral.
struct AltPin {
  Pin pin;
  std::uint8_t af;
};

constexpr bool valid(AltPin p) {
  return p.pin.number <= 15U && p.af <= 15U;
}

constexpr std::uintptr_t port_base(Port p) {
  return 0x4002'0000U + 0x400U * static_cast<std::uintptr_t>(p);
}

inline constexpr std::uintptr_t kModer = 0x00;
inline constexpr std::uintptr_t kOtyper = 0x04;
inline constexpr std::uintptr_t kOspeedr = 0x08;
inline constexpr std::uintptr_t kPupdr = 0x0C;
inline constexpr std::uintptr_t kBsrr = 0x18;
inline constexpr std::uintptr_t kAfrl = 0x20;
inline constexpr std::uintptr_t kAfrh = 0x24;

enum class Pull : std::uint8_t { None = 0, Up = 1, Down = 2 };

/// Enables the port clock and muxes the pin to its alternate function (push-pull, high speed).
void configure_alternate(AltPin p, Pull pull = Pull::None);

}  // namespace hal::stm32f7::gpio
