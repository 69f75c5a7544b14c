// SPDX-License-Identifier: MIT
#pragma once
#include <string>

#include "sim/report/report_data.hpp"

namespace sim::report {

/// Plan (dashed grey) and every flown path of one panel, equal-aspect metres, north up.
std::string path_figure(const PathPanel& panel);

}  // namespace sim::report
