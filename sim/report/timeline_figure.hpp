// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include "sim/report/report_data.hpp"

namespace sim::report {

/// The failure timeline: one block per seed with a lane per actuator, filled while it is failed;
/// the switch-on time is marked. x: sim time, s.
std::string timeline_figure(const std::vector<TimelineRow>& rows,
                            const std::vector<std::string>& actuator_names, double duration_s);

}  // namespace sim::report
