// SPDX-License-Identifier: MIT
#pragma once
#include <cstdio>
#include <string_view>

#include "hal/console.hpp"

namespace hal::host {

/// The SITL console: text to a stdio stream (stdout by default).
class StdoutConsole {
 public:
  explicit StdoutConsole(std::FILE* out = stdout) : out_(out) {}
  void write(std::string_view s) { std::fwrite(s.data(), 1, s.size(), out_); }

 private:
  std::FILE* out_;
};
static_assert(hal::Console<StdoutConsole>);

}  // namespace hal::host
