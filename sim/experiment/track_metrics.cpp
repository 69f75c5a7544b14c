// SPDX-License-Identifier: MIT
#include "sim/experiment/track_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sim::experiment {

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

TrackMetrics track_metrics(std::span<const LegSample> track, std::span<const Point2> plan,
                           std::size_t first_waypoint, std::span<const double> onsets_s) {
  TrackMetrics m;
  if (plan.size() < 2) return m;
  const std::size_t items = plan.size() - 1;
  if (first_waypoint >= items) return m;
  std::vector<double> t;
  std::vector<double> e;
  for (const LegSample& s : track) {
    if (s.item < first_waypoint) continue;
    const std::size_t cur = std::min(s.item, items - 1);  // past the last item: its leg
    const std::size_t lo = std::max(first_waypoint, cur > 0 ? cur - 1 : 0);
    const std::size_t hi = std::min(items - 1, cur + 1);
    double best = HUGE_VAL;
    for (std::size_t i = lo; i <= hi; ++i)
      best = std::min(best, segment_distance(s.ne, plan[i], plan[i + 1]));
    t.push_back(s.t_s);
    e.push_back(best);
  }
  m.samples = e.size();
  if (e.empty()) return m;
  double ss = 0.0;
  double mx = 0.0;
  std::size_t off = 0;
  for (const double v : e) {
    ss += v * v;
    mx = std::max(mx, v);
    if (v > kOffTrackM) ++off;
  }
  m.rms_xtrack_m = std::sqrt(ss / static_cast<double>(e.size()));
  m.max_xtrack_m = mx;
  m.off_track_fraction = static_cast<double>(off) / static_cast<double>(e.size());
  double sum = 0.0;
  for (const double t0 : onsets_s) {
    double peak = -1.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] >= t0 && t[i] <= t0 + kOnsetWindowS) peak = std::max(peak, e[i]);
    }
    if (peak < 0.0) continue;
    sum += peak;
    ++m.onsets;
  }
  if (m.onsets > 0) m.onset_deviation_m = sum / static_cast<double>(m.onsets);
  return m;
}

}  // namespace sim::experiment
