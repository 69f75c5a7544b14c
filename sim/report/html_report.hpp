// SPDX-License-Identifier: MIT
#pragma once
#include <filesystem>
#include <string>

#include "sim/report/report_data.hpp"

namespace sim::report {

/// Writes every figure as <dir>/<name>.svg and the one self-contained page <dir>/index.html that
/// inlines them (no scripts, no external resources). Returns the page's path. Throws
/// std::runtime_error naming a file that cannot be written.
std::filesystem::path write_report(const std::filesystem::path& dir, const ReportData& data);

}  // namespace sim::report
