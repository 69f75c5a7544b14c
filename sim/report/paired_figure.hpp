// SPDX-License-Identifier: MIT
#pragma once
#include <string>

#include "sim/report/report_data.hpp"

namespace sim::report {

/// Paired differences per seed, one column per comparison: a dot per seed (filled when the
/// comparison is significant), the mean as a bar and its 95% interval as a whisker, and the zero
/// line (no difference).
std::string paired_figure(const PairedFigureData& data);

}  // namespace sim::report
