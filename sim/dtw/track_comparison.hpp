// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "shared/core/mission_item.hpp"
#include "sim/dtw/dtw.hpp"
#include "sim/dtw/point2.hpp"

namespace sim {

/// The horizontal path a mission asks for, from home: home, then every item's position in order
/// (RETURN_TO_LAUNCH goes back to home, and ends the path as PX4 ends the mission there).
std::vector<Point2> mission_polyline(std::span<const fc::MissionItem> items);

/// Flown track against its plan, the paper's way: the plan polyline is resampled by arc length to
/// as many points as the track has, then DTW (options.window etc.) with Euclidean cost in metres.
DtwResult compare_track_to_plan(std::span<const Point2> track,
                                std::span<const Point2> plan_polyline,
                                const DtwOptions& options = {});

/// One pair of the self-similarity baseline.
struct TrackPair {
  std::size_t first = 0;
  std::size_t second = 0;
  DtwResult result;
};

/// Self-similarity of clean flights: every flight against every other (i < j), as the paper's
/// baseline for how much two fault-free flights of the same plan differ.
std::vector<TrackPair> self_similarity(std::span<const std::vector<Point2>> tracks,
                                       const DtwOptions& options = {});

}  // namespace sim
