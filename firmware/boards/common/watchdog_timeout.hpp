// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/core/schedule.hpp"

namespace fw {

/// The main loop kicks the watchdog once per period (fc::kBaseTickUs, 4 ms); a loop that has not
/// kicked for kWatchdogPeriods periods is taken as hung and the MCU resets. The margin covers the
/// longest legitimate gap between kicks (measured by the QEMU watchdog test,
/// firmware/boards/README.md) and the STM32F7 LSI running up to 47 kHz instead of 32 (the IWDG then
/// expires after 0.68 of the nominal timeout), and the CMSDK watchdog's warning interrupt at half
/// the timeout.
inline constexpr std::uint32_t kWatchdogPeriods = 25;
inline constexpr std::uint32_t kWatchdogTimeoutUs = kWatchdogPeriods * fc::kBaseTickUs;  // 100 ms
static_assert(kWatchdogTimeoutUs % 1000U == 0U, "the IWDG takes whole milliseconds");

}  // namespace fw
