// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "sim/dtw/point2.hpp"

namespace sim {

/// `count` points spread uniformly by arc length along a polyline, first and last vertex included
/// (the paper's resampling of the plan to the flown track's length: at near-constant ground speed,
/// equal arc length is near-constant time spacing). Zero-length segments are skipped; a polyline of
/// one point (or of zero length) gives `count` copies of it. count = 1 gives the first vertex.
/// Throws std::invalid_argument for an empty polyline, count 0 or a non-finite vertex (naming it).
std::vector<Point2> resample_by_arc_length(std::span<const Point2> polyline, std::size_t count);

/// Total length of a polyline, m.
double polyline_length(std::span<const Point2> polyline);

}  // namespace sim
