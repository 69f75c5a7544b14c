// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

namespace hal {

/// Byte stream (UART, TCP socket in SITL/HIL). Non-blocking on both sides.
template <class T>
concept SerialPort = requires(T& p, std::span<const std::uint8_t> out, std::span<std::uint8_t> in) {
  { p.write(out) } -> std::same_as<std::size_t>;   ///< bytes accepted (the rest is the caller's)
  { p.read(in) } -> std::same_as<std::size_t>;     ///< bytes copied into `in`, 0 when none waiting
  { p.dropped() } -> std::same_as<std::uint32_t>;  ///< bytes lost to overrun since start
};

}  // namespace hal
