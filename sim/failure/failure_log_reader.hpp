// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_table.hpp"
#include "sim/failure/failure_observations.hpp"

namespace sim {

/// What the readers check observations against.
struct FitInputModel {
  const fc::FailureTable* table = nullptr;  ///< the valid states (and timeline indices)
  fc::FailureConfig config{};               ///< step period, table kind, max order
  float trans_freq_hz = 0.5F;               ///< FW_AF_TRANS_FREQ in force (checked in ULogs)
  std::string table_file;                   ///< non-empty: the valid states are this file's
  std::uint64_t max_gap_us = 0;             ///< ULog: a longer silence splits the segment
};

/// Every file format `fwsim failure fit` reads, told apart by their first bytes:
///  - a ULog (magic "ULog"): its failure_state samples from the failure switch-on (the first
///    sample whose `transitions` is non-zero; step k at switch-on + k T) to the log's end; a
///    silence longer than max_gap_us or a dropout message splits it;
///  - a timeline CSV ("time_us,state", failure_timeline_csv.hpp): time since switch-on and state
///    index, each entry holding until the next, from ground at 0 to the last entry;
///  - a labelled CSV ("time_s,failed"): seconds and the set of failed actuators ("AIL_L+RUD";
///    empty or "none" for none), each holding until the next line; a line "T,end" ends the
///    observed span at T (a gap follows: the next line starts a new segment).
/// Every state must be one of model.table's (error: file, line, and whether widening the rules
/// would admit it). Throws FailureInputError.
std::vector<ObservedSegment> read_fit_input(const std::string& path, const FitInputModel& model);
std::vector<ObservedSegment> parse_fit_input(std::string_view bytes, std::string_view source,
                                             const FitInputModel& model);

/// Why `mask` is not a valid state of the model, with what would admit it.
std::string invalid_state_reason(std::uint8_t mask, const FitInputModel& model);

}  // namespace sim
