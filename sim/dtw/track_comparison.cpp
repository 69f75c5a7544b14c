// SPDX-License-Identifier: MIT
#include "sim/dtw/track_comparison.hpp"

#include "shared/control/mission_controller.hpp"
#include "sim/dtw/resample.hpp"

namespace sim {

std::vector<Point2> mission_polyline(std::span<const fc::MissionItem> items) {
  std::vector<Point2> path;
  path.reserve(items.size() + 1);
  path.push_back({0.0, 0.0});
  // The items in the order they are flown: DO_JUMPs unrolled as the mission controller flies
  // them (a jump's loop is in the path as many times as it is flown).
  std::vector<std::uint16_t> jump_counts(fc::MissionController::kMaxJumps, 0);
  float airspeed_m_s = 0.0F;
  std::size_t i = 0;
  while (true) {
    const std::size_t from = i;
    i = fc::next_flown_item(items, i, jump_counts, airspeed_m_s).index;
    // An item without a position keeps item i's leg plan[i] -> plan[i + 1].
    for (std::size_t k = from; k < i && k < items.size(); ++k) path.push_back(path.back());
    if (i >= items.size()) break;
    const fc::MissionItem& it = items[i];
    if (it.command == fc::MissionCommand::ReturnToLaunch) {
      path.push_back({0.0, 0.0});
      break;
    }
    path.push_back({static_cast<double>(it.north_m), static_cast<double>(it.east_m)});
    ++i;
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
