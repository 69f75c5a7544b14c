// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/report/report_data.hpp"

namespace sim::report {

/// The lanes of a run's timeline: every actuator (so an actuator-only run's figure is the same
/// whichever actuators failed), then each sensor with a bit in `failed` (the components that
/// failed in any flight, fc::ComponentMask), in the chain's bit order.
std::vector<TimelineLane> component_lanes(std::uint16_t failed);

/// The failure timeline: one block per seed with a lane per component (actuator or sensor),
/// filled while it is failed; the switch-on time is marked. x: sim time, s.
std::string timeline_figure(const std::vector<TimelineRow>& rows,
                            const std::vector<TimelineLane>& lanes, double duration_s);

}  // namespace sim::report
