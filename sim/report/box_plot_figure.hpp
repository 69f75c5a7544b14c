// SPDX-License-Identifier: MIT
#pragma once
#include <string>

#include "sim/report/report_data.hpp"

namespace sim::report {

/// Tukey box plot (box: quartiles, line: median, whiskers: the furthest points within 1.5 IQR,
/// circles: the points beyond), grouped by category, one colour per series; every sample point is
/// also drawn (small ensembles). Empty samples are labelled "none".
std::string box_plot_figure(const BoxPlotData& data);

}  // namespace sim::report
