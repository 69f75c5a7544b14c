// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// geofence_result (PX4 v1.10's names and types): the navigator's geofence check. Logged at the
/// first check and whenever it changes (PX4 publishes every check; the values between changes are
/// the same).
struct GeofenceResult {
  static constexpr std::string_view kName = "geofence_result";
  static constexpr std::string_view kFormat =
      "geofence_result:uint64_t timestamp;bool geofence_violated;uint8_t geofence_action;bool "
      "home_required;";
  static constexpr std::size_t kSize = 11;

  std::uint64_t timestamp = 0;       ///< us
  bool geofence_violated = false;    ///< outside the fence, or past GF_MAX_HOR_DIST / _VER_DIST
  std::uint8_t geofence_action = 1;  ///< GF_ACTION: 0 none, 1 warn, 2 loiter, 3 RTL
  bool home_required = false;        ///< GF_MAX_HOR_DIST or GF_MAX_VER_DIST is on

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).boolean(geofence_violated).u8(geofence_action).boolean(home_required);
  }
};
static_assert(topic_consistent<GeofenceResult>());

}  // namespace fc::ulog
