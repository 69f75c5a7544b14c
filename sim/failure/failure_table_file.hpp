// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shared/failure/failure_table.hpp"

namespace sim {

/// A user failure table read from JSON. Format (documented in sim/failure/README.md):
///   {
///     "states": [[], ["AIL_L"], ["AIL_R"], ["AIL_L", "RUD"]],   // state 0 must be [] (ground)
///     "matrix": [[0.4, 0.3, 0.3, 0.0],                          // row = from, column = to
///                [0.5, 0.3, 0.0, 0.2], ...],                     // each row sums to 1 (+-1e-6)
///     "allow_unreachable": false                                 // optional
///   }
/// Probabilities become 2^-32 weights by the largest-remainder method (row normalised, floors,
/// then one unit to the largest fractional parts, ties to the lower index): exact sum 2^32.
struct LoadedFailureTable {
  fc::FailureTable table;
  std::vector<std::string> warnings;  ///< e.g. unreachable states when they are allowed
};

/// `source` names the input in messages (the file name). Throws FailureInputError.
LoadedFailureTable parse_failure_table(std::string_view json_text, std::string_view source,
                                       bool allow_unreachable = false);
LoadedFailureTable load_failure_table_file(const std::string& path, bool allow_unreachable = false);

/// FNV-1a 64 of the table as flown (the state count, each state's mask, then every weight
/// [from][to] as 8 bytes, little-endian): the same for two files that load to the same table,
/// whatever their spacing or number format. Flights record it, and resume and merge compare it.
std::uint64_t failure_table_fnv1a64(const fc::FailureTable& table);

/// Row-sum tolerance of the file's probabilities.
inline constexpr double kRowSumTolerance = 1e-6;

}  // namespace sim
