// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstdint>
#include <type_traits>

#include "hal/clock.hpp"
#include "hal/console.hpp"
#include "hal/cycle_counter.hpp"
#include "hal/pwm_output.hpp"
#include "hal/serial_port.hpp"

namespace fw {

/// What the flight application needs from a board. Every board (pixhawk4, qemu-m7) models it with
/// its own HAL types, so the application is one template instantiated per board, no virtuals.
template <class B>
concept Board = requires(B& b, std::uint64_t t_us, std::uint64_t loops) {
  requires hal::Clock<std::remove_cvref_t<decltype(b.clock())>>;
  requires hal::CycleCounter<std::remove_cvref_t<decltype(b.cycles())>>;
  requires hal::Console<std::remove_cvref_t<decltype(b.console())>>;
  requires hal::SerialPort<std::remove_cvref_t<decltype(b.telemetry())>>;  ///< MAVLink link
  requires hal::PwmOutput<std::remove_cvref_t<decltype(b.pwm())>>;
  { b.kick_watchdog() } -> std::same_as<void>;
  { b.idle_until_us(t_us) } -> std::same_as<void>;  ///< sleep (WFI) until the clock reaches t_us
  { b.keep_running(loops) } -> std::same_as<bool>;  ///< false ends the loop (QEMU runs are bounded)
  { B::kName } -> std::convertible_to<const char*>;
  { B::kCostUnit } -> std::convertible_to<const char*>;  ///< what cycles() counts, e.g. "cycles"
};

}  // namespace fw
