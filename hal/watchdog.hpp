// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstdint>

namespace hal {

/// A hardware watchdog: once started it resets the MCU unless kicked within kTimeoutUs. The timeout
/// is a template argument of the backend, so its register values are computed and range-checked at
/// compile time; kick() is a store or a few, cheap enough for every main-loop period.
/// Backends: hal::stm32f7::IndependentWatchdog (IWDG), hal::mps2::CmsdkWatchdog.
template <class T>
concept Watchdog = requires(T& w) {
  { T::kTimeoutUs } -> std::convertible_to<std::uint32_t>;  ///< reset this long after the last kick
  { w.start() } -> std::same_as<void>;                      ///< cannot be stopped afterwards
  { w.kick() } -> std::same_as<void>;
};

}  // namespace hal
