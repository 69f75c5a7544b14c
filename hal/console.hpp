// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <string_view>

namespace hal {

/// Human-readable text output (NSH-style console on UART7, semihosting in QEMU, stdout in SITL).
template <class T>
concept Console = requires(T& c, std::string_view s) {
  { c.write(s) } -> std::same_as<void>;
};

}  // namespace hal
