// SPDX-License-Identifier: MIT
#pragma once
// The lock-step HIL exchange on the board clock: the simulator sends a step ([HIL_GPS],
// RC_CHANNELS, then HIL_SENSOR in sensor mode; RC_CHANNELS, then HIL_STATE_QUATERNION in state
// mode; "state" below is either) and waits for our reply. While bytes flow, a period
// polls until the next state or its end; otherwise it sleeps to the period's end first (QEMU
// back-pressures the UART, so nothing is lost meanwhile). Without a state for FW_FS_STATE_T
// (fc::FailsafeConfig::state_loss_timeout_us, board clock) the HIL state is lost.
#include <cstdint>
#include <optional>

#include "firmware/app/flight_app.hpp"
#include "firmware/boards/common/board.hpp"
#include "firmware/hil/hil_link.hpp"
#include "shared/failsafe/loss_monitor.hpp"

namespace fw {

/// Without received bytes for this long the loop stops waiting for states within a period. (The
/// outputs' failsafe is FW_FS_STATE_T, fc::FailsafeConfig::state_loss_timeout_us.)
inline constexpr std::uint64_t kLinkLostUs = 500'000;

class HilSession {
 public:
  explicit HilSession(std::uint32_t state_loss_timeout_us) : state_(state_loss_timeout_us) {}

  /// Polls `link` for the next state until `deadline_us` (board clock), through `poll(link)` (the
  /// perf reporter times the polls); answers owed acks while waiting (a command stops the poll).
  /// True with a new state.
  template <Board B, class Poll>
  bool wait(B& board, HilLink& link, std::uint64_t deadline_us, Poll&& poll) {
    auto& clock = board.clock();
    const bool linked = rx_bytes_ != 0U && clock.now_us() - last_rx_board_us_ < kLinkLostUs;
    if (!linked) board.idle_until_us(deadline_us);
    bool fresh = poll(link);
    while (linked && !fresh && !link.shutdown_requested() && clock.now_us() < deadline_us) {
      if (link.ack_pending()) link.send_pending_acks(board.telemetry());
      fresh = poll(link);
    }
    return fresh;
  }
  /// After the period's polls: bytes that came keep the link alive.
  void note_bytes(const HilLink& link, std::uint64_t board_us) {
    if (link.parser_stats().bytes != rx_bytes_) {
      rx_bytes_ = link.parser_stats().bytes;
      last_rx_board_us_ = board_us;
    }
  }

  /// Passes a new GCS HEARTBEAT to the app (data-link failsafe), on the states' clock `t_us`, the
  /// one the app's failsafe reads.
  void pass_gcs_heartbeat(const HilLink& link, FlightApp& app, std::uint64_t t_us) {
    if (link.stats().gcs_heartbeats != gcs_heartbeats_) {
      gcs_heartbeats_ = link.stats().gcs_heartbeats;
      app.on_gcs_heartbeat(t_us);
    }
  }

  /// A state was flown at `board_us`.
  void state_flown(std::uint64_t board_us) {
    have_state_ = true;
    state_.arrived(board_us);
  }
  /// The HIL state's loss or return at `board_us`, if either happened.
  fc::LossChange update(std::uint64_t board_us) { return state_.update(board_us); }

  bool have_state() const { return have_state_; }
  /// States are flowing: the outputs follow the app.
  bool flying() const { return have_state_ && !state_.lost(); }

 private:
  fc::LossMonitor state_;  ///< board clock
  std::uint32_t gcs_heartbeats_ = 0;
  std::uint64_t last_rx_board_us_ = 0;
  std::uint32_t rx_bytes_ = 0;
  bool have_state_ = false;
};

}  // namespace fw
