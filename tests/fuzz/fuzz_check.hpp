// SPDX-License-Identifier: MIT
#pragma once
// What every loader's fuzz target checks: an input is either accepted or refused with one of the
// loader's documented error types, whose message starts with the input's name ("FILE: ...").
// Anything else (another exception type, an abort, a sanitizer report) is a finding.
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace fuzz {

inline void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
  }
}

/// The message of a refused input names the input first.
inline void check_error_names_input(std::string_view message, std::string_view source) {
  if (message.size() <= source.size() + 2 || message.substr(0, source.size()) != source ||
      message.substr(source.size(), 2) != ": ") {
    std::fprintf(stderr, "error message does not start with \"%.*s: \": %.*s\n",
                 static_cast<int>(source.size()), source.data(), static_cast<int>(message.size()),
                 message.data());
    std::abort();
  }
}

}  // namespace fuzz
