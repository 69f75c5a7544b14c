// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/plan/geofence.hpp"
#include "shared/plan/geofence_params.hpp"

namespace fc {

/// PX4 v1.10's geofence check of one position (navigator Geofence::check): a breach when
/// GF_MAX_HOR_DIST > 0 and the horizontal distance from home is at least that, when
/// GF_MAX_VER_DIST > 0 and the height above home is at least that, or when the position is
/// outside the fence's areas (Geofence::contains). Position m from home, altitude m above home.
bool geofence_breached(const Geofence& fence, const GeofenceConfig& cfg, float north_m,
                       float east_m, float alt_m);

/// The navigator's periodic check: every kCheckIntervalUs (PX4 v1.10's GEOFENCE_CHECK_INTERVAL,
/// 200 ms) while GF_ACTION is not 0, and a count of breaches (each entry into violation).
class GeofenceMonitor {
 public:
  static constexpr std::uint64_t kCheckIntervalUs = 200'000;

  struct Result {
    bool checked = false;         ///< a check ran on this call
    bool breach_started = false;  ///< violated now, not at the check before
  };

  /// `fence` may be empty (the GF_MAX_* limits still apply).
  Result update(std::uint64_t now_us, const Geofence& fence, const GeofenceConfig& cfg,
                float north_m, float east_m, float alt_m);

  bool violated() const { return violated_; }
  std::uint32_t breaches() const { return breaches_; }
  std::uint64_t last_breach_us() const { return last_breach_us_; }

 private:
  std::uint64_t last_check_us_ = 0;
  bool checked_once_ = false;
  bool violated_ = false;
  std::uint32_t breaches_ = 0;
  std::uint64_t last_breach_us_ = 0;
};

}  // namespace fc
