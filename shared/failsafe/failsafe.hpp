// SPDX-License-Identifier: MIT
#pragma once
// The link-loss failsafe of PX4 v1.10's commander (set_nav_state, set_link_loss_nav_state) for a
// fixed wing, plus the loss of the vehicle state itself. Pure: the caller gives the times and
// flags each tick; integer microseconds, no heap, no clock reads.
#include <cstdint>
#include <optional>
#include <span>

#include "shared/failsafe/failsafe_config.hpp"
#include "shared/failsafe/failsafe_types.hpp"

namespace fc {

/// What the failsafe sees on one tick. "Last" times are only read when their `*_seen` is true.
struct FailsafeInput {
  std::uint64_t now_us = 0;
  bool rc_seen = false;             ///< a usable RC frame arrived at least once
  std::uint64_t rc_last_us = 0;     ///< time of the last usable RC frame
  bool gcs_seen = false;            ///< a GCS HEARTBEAT arrived at least once
  std::uint64_t gcs_last_us = 0;    ///< time of the last GCS HEARTBEAT
  bool state_seen = false;          ///< a finite, advancing vehicle state arrived at least once
  std::uint64_t state_last_us = 0;  ///< time of the last one
  bool landed = true;
  bool mission_finished = false;
  /// The navigator's auto-recovery (PX4 mission_result): stay in it in Mission when the link is
  /// back, and the request to terminate (latched, as PX4's force_failsafe).
  bool stay_in_failsafe = false;
  bool flight_termination = false;
};

/// True if an RC frame carries the receiver's failsafe value (PX4 RC_FAILS_THR: the failsafe
/// channel below the threshold, the threshold set below the channel's 1000 us minimum). Such a
/// frame counts as no frame. An absent channel (0 us) is not a failsafe value.
constexpr bool rc_failsafe_value(std::span<const std::uint16_t> pulse_us, const FailsafeConfig& c) {
  if (c.rc_fails_thr_us == 0 || c.rc_fails_channel == 0 || c.rc_fails_channel > pulse_us.size()) {
    return false;
  }
  const std::uint16_t v = pulse_us[c.rc_fails_channel - 1U];
  return v != 0 && v < c.rc_fails_thr_us;
}

/// The nav state of a mode when no failsafe acts.
NavState nominal(FlightMode m);

class Failsafe {
 public:
  explicit Failsafe(const FailsafeConfig& config = {}) : config_(config) {}

  /// The pilot or the ground station selects a mode (effective from the next update()).
  void set_mode(FlightMode m) { mode_ = m; }
  FlightMode mode() const { return mode_; }

  /// One decision: updates the losses and the nav state; an event when either changed.
  NavState update(const FailsafeInput& in);

  NavState nav_state() const { return nav_; }
  std::uint8_t causes() const { return causes_; }  ///< failsafe_cause bits in force
  bool rc_lost() const { return (causes_ & failsafe_cause::kRcLoss) != 0; }
  bool data_link_lost() const { return (causes_ & failsafe_cause::kDataLinkLoss) != 0; }
  bool state_lost() const { return (causes_ & failsafe_cause::kStateLoss) != 0; }
  /// Data-link losses since start (PX4 data_link_lost_counter): the auto-recovery's NAV_DLL_N.
  std::uint32_t data_link_loss_count() const { return dl_loss_count_; }
  /// The change made by the last update(), if any.
  const std::optional<FailsafeEvent>& event() const { return event_; }
  const FailsafeConfig& config() const { return config_; }

 private:
  NavState decide(const FailsafeInput& in);
  /// PX4 set_link_loss_nav_state: the action's nav state (Disabled keeps `fallback`, 4 gives
  /// `recovery`, the loss's own auto-recovery state).
  NavState link_loss_state(LinkLossAction a, NavState fallback, NavState recovery);

  FailsafeConfig config_;
  FlightMode mode_ = FlightMode::Mission;
  FlightMode decided_mode_ = FlightMode::Mission;  ///< mode_ as of the last update()
  NavState nav_ = NavState::Mission;
  std::uint8_t causes_ = 0;
  std::uint32_t dl_loss_count_ = 0;
  bool terminated_ = false;
  std::optional<FailsafeEvent> event_{};
};

}  // namespace fc
