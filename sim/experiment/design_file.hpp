// SPDX-License-Identifier: MIT
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sim/experiment/experiment_design.hpp"

namespace sim::experiment {

/// A design file that cannot be used: the message is "FILE: key.path: problem" (or
/// "FILE:LINE:COL: problem" for TOML syntax).
struct DesignFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Reads a design file (TOML; the format is in sim/experiment/README.md). Keys left out keep
/// default_design(false)'s values; no [[controller]] keeps the default controllers and no
/// [[condition]] the default conditions. Unknown keys, wrong types and empty lists are errors.
/// The whole design is checked with validate() before it is returned.
ExperimentDesign read_design_file(const std::filesystem::path& path);
/// The same from text; `name` stands for the file in messages.
ExperimentDesign parse_design_toml(std::string_view text, std::string_view name);

/// The design as a design file that reads back to the same design (every key written).
std::string design_toml(const ExperimentDesign& d);

}  // namespace sim::experiment
