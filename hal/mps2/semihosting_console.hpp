// SPDX-License-Identifier: MIT
#pragma once
#include <string_view>

#include "hal/console.hpp"
#include "hal/mps2/semihosting.hpp"

namespace hal::mps2 {

/// hal::Console on the semihosting channel (QEMU's stdout).
class SemihostingConsole {
 public:
  void write(std::string_view s) { semihosting::write(s); }
};
static_assert(hal::Console<SemihostingConsole>);

}  // namespace hal::mps2
