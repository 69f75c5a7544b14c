// SPDX-License-Identifier: MIT
#include "shared/plan/geofence_monitor.hpp"

#include <cmath>

namespace fc {

bool geofence_breached(const Geofence& fence, const GeofenceConfig& cfg, float north_m,
                       float east_m, float alt_m) {
  if (cfg.max_hor_dist_m > 0.0F && std::hypot(north_m, east_m) >= cfg.max_hor_dist_m) return true;
  if (cfg.max_ver_dist_m > 0.0F && alt_m >= cfg.max_ver_dist_m) return true;
  return !fence.contains(north_m, east_m);
}

GeofenceMonitor::Result GeofenceMonitor::update(std::uint64_t now_us, const Geofence& fence,
                                                const GeofenceConfig& cfg, float north_m,
                                                float east_m, float alt_m) {
  Result r;
  if (cfg.action == GeofenceAction::None) return r;  // v1.10 does not check with no action
  if (checked_once_ && now_us - last_check_us_ < kCheckIntervalUs) return r;
  checked_once_ = true;
  last_check_us_ = now_us;
  r.checked = true;
  const bool violated = geofence_breached(fence, cfg, north_m, east_m, alt_m);
  r.breach_started = violated && !violated_;
  if (r.breach_started) {
    ++breaches_;
    last_breach_us_ = now_us;
  }
  violated_ = violated;
  return r;
}

}  // namespace fc
