// SPDX-License-Identifier: MIT
#include "sim/dtw/track_comparison.hpp"

#include "sim/dtw/resample.hpp"

namespace sim {

std::vector<Point2> mission_polyline(std::span<const fc::MissionItem> items) {
  std::vector<Point2> path;
  path.reserve(items.size() + 1);
  path.push_back({0.0, 0.0});
  for (const auto& it : items) {
    if (it.command == fc::MissionCommand::ReturnToLaunch) {
      path.push_back({0.0, 0.0});
      break;
    }
    if (it.command == fc::MissionCommand::ChangeSpeed || it.command == fc::MissionCommand::DoJump) {
      // No position: item i's leg stays plan[i] -> plan[i + 1] (the track metrics index legs by
      // item). A DO_JUMP's loop is drawn once; the legs flown again after the jump are the same.
      path.push_back(path.back());
      continue;
    }
    path.push_back({static_cast<double>(it.north_m), static_cast<double>(it.east_m)});
  }
  return path;
}

DtwResult compare_track_to_plan(std::span<const Point2> track,
                                std::span<const Point2> plan_polyline, const DtwOptions& options) {
  const std::vector<Point2> plan =
      resample_by_arc_length(plan_polyline, track.empty() ? 1 : track.size());
  return dtw(track, plan, options);
}

std::vector<TrackPair> self_similarity(std::span<const std::vector<Point2>> tracks,
                                       const DtwOptions& options) {
  std::vector<TrackPair> pairs;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      pairs.push_back({i, j, dtw(tracks[i], tracks[j], options)});
    }
  }
  return pairs;
}

}  // namespace sim
