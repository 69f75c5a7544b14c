// SPDX-License-Identifier: MIT
#include "sim/dtw/resample.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sim {

double polyline_length(std::span<const Point2> polyline) {
  double len = 0.0;
  for (std::size_t k = 1; k < polyline.size(); ++k) {
    len += std::hypot(polyline[k].x - polyline[k - 1].x, polyline[k].y - polyline[k - 1].y);
  }
  return len;
}

std::vector<Point2> resample_by_arc_length(std::span<const Point2> polyline, std::size_t count) {
  if (polyline.empty()) throw std::invalid_argument("resample: polyline is empty");
  if (count == 0) throw std::invalid_argument("resample: point count is 0");
  for (std::size_t k = 0; k < polyline.size(); ++k) {
    if (!std::isfinite(polyline[k].x) || !std::isfinite(polyline[k].y)) {
      throw std::invalid_argument("resample: polyline vertex " + std::to_string(k) +
                                  " is not finite");
    }
  }
  std::vector<Point2> out;
  out.reserve(count);
  const double total = polyline_length(polyline);
  if (count == 1 || total == 0.0) {
    out.assign(count, polyline.front());
    return out;
  }

  // Walk the segments once; target k sits at arc length total * k / (count - 1).
  std::size_t seg = 1;
  double seg_start = 0.0;  // arc length at polyline[seg - 1]
  double seg_len = std::hypot(polyline[1].x - polyline[0].x, polyline[1].y - polyline[0].y);
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const double s = total * static_cast<double>(k) / static_cast<double>(count - 1);
    while (seg + 1 < polyline.size() && s > seg_start + seg_len) {
      seg_start += seg_len;
      ++seg;
      seg_len =
          std::hypot(polyline[seg].x - polyline[seg - 1].x, polyline[seg].y - polyline[seg - 1].y);
    }
    const Point2& p = polyline[seg - 1];
    const Point2& q = polyline[seg];
    const double t =
        seg_len > 0.0 ? std::fmin(1.0, std::fmax(0.0, (s - seg_start) / seg_len)) : 0.0;
    out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
  }
  out.push_back(polyline.back());  // exactly the end, whatever the rounding of the sums
  return out;
}

}  // namespace sim
