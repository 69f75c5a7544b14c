// SPDX-License-Identifier: MIT
#pragma once
// Airframe files are JSON (format: sim/airframes/README.md). Every key is required and unknown
// keys are rejected, so a typo is an error rather than a silently defaulted coefficient.
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>

#include "sim/physics/airframe.hpp"

namespace sim {

/// A bad airframe file: the message names the file, the key and the problem.
class AirframeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads and validates an airframe file. Throws AirframeError.
Airframe load_airframe(const std::filesystem::path& file);

/// Parses and validates an airframe; `source` names the input in error messages.
Airframe airframe_from_json(const nlohmann::json& j, const std::string& source);

/// The same format (load_airframe(save) == the airframe).
nlohmann::json airframe_to_json(const Airframe& a);

}  // namespace sim
