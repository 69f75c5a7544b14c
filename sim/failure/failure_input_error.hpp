// SPDX-License-Identifier: MIT
#pragma once
#include <stdexcept>
#include <string>

namespace sim {

/// Bad failure-model input (table file, timeline CSV, options). The message names the input and
/// the problem, e.g. "table.json: state 3: unknown actuator \"AIL_X\"".
class FailureInputError : public std::runtime_error {
 public:
  explicit FailureInputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace sim
