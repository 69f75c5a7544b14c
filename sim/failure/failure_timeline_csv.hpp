// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shared/failure/failure_chain.hpp"
#include "shared/failure/failure_timeline_entry.hpp"

namespace sim {

/// Recorded failure timeline, CSV: header "time_us,state", then one line per entry:
/// time since switch-on in integer microseconds, non-decreasing, and the state index in the
/// failure table. Blank lines and lines starting with '#' are ignored.
void write_timeline_csv(std::ostream& out, std::span<const fc::FailureTimelineEntry> entries);
void write_timeline_csv_file(const std::string& path,
                             std::span<const fc::FailureTimelineEntry> entries);

/// `source` names the input in messages; `table_size` bounds the state index. Throws
/// FailureInputError naming the line and the problem.
std::vector<fc::FailureTimelineEntry> read_timeline_csv(std::istream& in, std::string_view source,
                                                        std::size_t table_size);
std::vector<fc::FailureTimelineEntry> read_timeline_csv(std::string_view text,
                                                        std::string_view source,
                                                        std::size_t table_size);
std::vector<fc::FailureTimelineEntry> read_timeline_csv_file(const std::string& path,
                                                             std::size_t table_size);

/// The timeline entry a chain event stands for (sampled steps and replays), for recording.
std::optional<fc::FailureTimelineEntry> timeline_entry_of(const fc::ChainTransition& t);

}  // namespace sim
