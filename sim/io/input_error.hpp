// SPDX-License-Identifier: MIT
#pragma once
#include <stdexcept>
#include <string>

namespace sim::io {

/// A bad input file. The message is "FILE: key.path: problem" when the problem is at a key,
/// "FILE: not valid JSON: line L, column C: problem" for syntax, "FILE: problem" for the file
/// itself; it never quotes more than a short piece of the document.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sim::io
