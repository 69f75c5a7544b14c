// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <limits>
#include <span>

#include "sim/dtw/point2.hpp"

namespace sim::experiment {

/// One sample of a flown track with the mission item being flown to at that time.
struct LegSample {
  double t_s = 0.0;      ///< sim time, s
  Point2 ne;             ///< horizontal position, m (x north, y east)
  std::size_t item = 0;  ///< mission item index being flown to
};

inline constexpr double kOffTrackM = 20.0;     ///< "off track": cross-track error above this, m
inline constexpr double kOnsetWindowS = 10.0;  ///< the window after a failure onset, s

/// Path-following metrics beside DTW, from the track and the planned legs.
/// Cross-track error of a sample: its distance to the nearest of the legs around the item being
/// flown to (the previous, the current and the next leg, as segments; the leg to item i runs from
/// item i-1, or home for the first waypoint, to item i). Samples before the first waypoint (the
/// climb-out) are not path following and are left out.
struct TrackMetrics {
  std::size_t samples = 0;  ///< samples measured (after the climb-out)
  double rms_xtrack_m = std::numeric_limits<double>::quiet_NaN();
  double max_xtrack_m = std::numeric_limits<double>::quiet_NaN();
  double off_track_fraction = std::numeric_limits<double>::quiet_NaN();  ///< samples > kOffTrackM
  /// Per failure onset, the largest cross-track error in [onset, onset + kOnsetWindowS]; the mean
  /// over the onsets that have samples in their window. NaN without onsets.
  double onset_deviation_m = std::numeric_limits<double>::quiet_NaN();
  std::size_t onsets = 0;  ///< onsets with samples in their window
};

/// `plan`: home then every mission item (mission_polyline), so the leg to item i is
/// plan[i] -> plan[i + 1]. `first_waypoint`: index of the first item that is not a take-off.
/// `onsets_s`: the times at which an actuator failed that had not been failed just before.
TrackMetrics track_metrics(std::span<const LegSample> track, std::span<const Point2> plan,
                           std::size_t first_waypoint, std::span<const double> onsets_s);

/// Distance from p to the segment a-b, m.
double segment_distance(Point2 p, Point2 a, Point2 b);

}  // namespace sim::experiment
