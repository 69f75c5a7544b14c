// SPDX-License-Identifier: MIT
#pragma once
// What a finished flight depends on and what it wrote, recorded beside its result when its
// worker ends (flights/<id>.sum) and checked on resume: the design (and the .plan's and the
// failure tables' content), the build of fwsim that flew it, the flight's own identity, and the
// size and hash of its result, track and log. A result whose files were truncated, edited, swapped
// or renamed, or that belongs to another design or another build, is flown again instead of
// entering the summary.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "sim/experiment/experiment_design.hpp"

namespace sim::experiment {

/// FNV-1a 64 of the design as stored (experiment.json), when the plan names a file of its bytes,
/// and of each condition's failure table as it loads (sim::failure_table_fnv1a64).
std::uint64_t design_hash(const ExperimentDesign& design);

/// Records flights/<id>.sum for the files <id>.json, <id>.csv and <id>.ulg that exist, flown by
/// `program` (program_identity() of the build that flew it).
void record_integrity(const std::filesystem::path& flights_dir, const std::string& id,
                      std::uint64_t design, std::string_view program);

/// nullopt when flights/<id>.sum exists, was recorded for `design` and `program`, and every file
/// it names has its recorded size and hash; otherwise what is wrong ("track <id>.csv: 1200 bytes,
/// recorded 64210").
std::optional<std::string> integrity_problem(const std::filesystem::path& flights_dir,
                                             const std::string& id, std::uint64_t design,
                                             std::string_view program);

/// The build recorded in flights/<id>.sum; nullopt when there is none (no record, or one written
/// before builds were recorded).
std::optional<std::string> recorded_program(const std::filesystem::path& flights_dir,
                                            const std::string& id);

}  // namespace sim::experiment
