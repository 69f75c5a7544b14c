// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string_view>

namespace hal {

/// Why the MCU last started, as a board reports it at boot. Each backend derives it from what its
/// hardware keeps: RCC_CSR on the STM32F7, a record in no-init RAM on QEMU's mps2 (no register
/// there survives a reset).
enum class ResetCause : std::uint8_t {
  PowerOn,   ///< power applied (or brown-out)
  Pin,       ///< the NRST pin
  Software,  ///< SYSRESETREQ, e.g. after a fault or at the end of a run
  Watchdog,  ///< the watchdog expired: the main loop stopped kicking it
  Unknown,   ///< not named by the hardware: mps2, a reset nothing recorded (e.g. QEMU's
             ///< system_reset); STM32F7, a low-power reset or no flag at all
};

constexpr std::string_view to_string(ResetCause c) {
  switch (c) {
    case ResetCause::PowerOn:
      return "power-on";
    case ResetCause::Pin:
      return "pin";
    case ResetCause::Software:
      return "software";
    case ResetCause::Watchdog:
      return "watchdog";
    case ResetCause::Unknown:
      break;
  }
  return "unknown";
}

}  // namespace hal
