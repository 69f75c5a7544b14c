// SPDX-License-Identifier: MIT
#pragma once
// The ground-station side of the firmware's MAVLink link, as PX4 v1.10 serves QGroundControl:
//   parameters: PARAM_REQUEST_LIST (every parameter, a few per call of service()),
//   PARAM_REQUEST_READ
//     (by name or index), PARAM_SET (range-checked through fc::ParamStore and the application's
//     configuration check; answered with PARAM_VALUE, a rejected value with the unchanged one and
//     a STATUSTEXT with the reason). INT32 values travel bytewise in the float, as PX4 sends them.
//   missions: MISSION_COUNT / MISSION_REQUEST_INT / MISSION_ITEM_INT / MISSION_ACK upload,
//     MISSION_REQUEST_LIST / MISSION_COUNT / MISSION_REQUEST(_INT) / MISSION_ITEM_INT download,
//     MISSION_CLEAR_ALL. Each item is read as it arrives (command, frame, position); when the last
//     one is in, the whole mission is checked with the rules a plan is loaded with
//     (fc::check_mission and the parameters' MissionConfig, landing slope included). An upload
//     fills the inactive slot and becomes the mission only then: a bad mission is answered with
//     its MISSION_ACK code and nothing changes (PX4's two dataman slots).
//   commands (COMMAND_LONG; the caller acks): MAV_CMD_DO_SET_MODE with PX4's custom modes,
//     MAV_CMD_COMPONENT_ARM_DISARM.
//   telemetry, once a ground station has spoken: SYS_STATUS 1 Hz, ATTITUDE 15 Hz,
//     GLOBAL_POSITION_INT 5 Hz, VFR_HUD 4 Hz (PX4's normal-mode rates), on the time the caller
//     gives (the states' time in a lock-stepped flight: the same frames on every run).
// Bounded: replies are encoded into a fixed outbox the caller drains after each receive; what
// does not fit is counted (the ground station retries, as QGC does). No heap, no clock.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "firmware/hil/local_projection.hpp"
#include "shared/control/mission_controller.hpp"
#include "shared/core/mission_item.hpp"
#include "shared/core/vehicle_state.hpp"
#include "shared/failsafe/failsafe_types.hpp"
#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/frame.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/mav_enums.hpp"
#include "shared/mavlink/mission_protocol.hpp"

namespace fc {
class ParamStore;
}

namespace fw {

/// Items a mission upload may have (the Hilbert mission has 342). PX4 v1.10 on a
/// memory-constrained board takes 50, on NuttX 2000; a larger one is MAV_MISSION_NO_SPACE.
inline constexpr std::size_t kGcsMissionCapacity = 400;

/// One mission item as the ground station sent it (kept for the download).
struct GcsMissionItem {
  std::array<float, 4> param{};
  std::int32_t x = 0;  ///< degE7
  std::int32_t y = 0;  ///< degE7
  float z = 0.0F;      ///< m, as the frame says
  std::uint16_t command = 0;
  std::uint8_t frame = 0;
  std::uint8_t autocontinue = 1;
};

/// Mission item -> local item about `home` (lat/lon degE7, alt mm AMSL). Relative and terrain
/// frames are heights above home (the simulated ground is flat); AMSL is made relative to home.
/// Returns the MISSION_ACK code: Accepted, or why the item cannot be flown.
fc::mavlink::MavMissionResult to_local(const GcsMissionItem& in, const LocalProjection& home,
                                       fc::MissionItem& out);

/// Why an uploaded mission cannot be flown: its MISSION_ACK code, the first offending item and,
/// when the mission checker refused it, the checker's reason (None: the item itself could not be
/// read, `result` says why).
struct GcsMissionCheck {
  fc::mavlink::MavMissionResult result = fc::mavlink::MavMissionResult::Accepted;
  std::size_t index = 0;
  fc::MissionError error = fc::MissionError::None;
  bool ok() const { return result == fc::mavlink::MavMissionResult::Accepted; }
};

/// The items about `home` into `out` (at least as long), then the mission checker with `config`
/// (the rules a plan is loaded with). An empty mission is refused (PX4: no mission available).
GcsMissionCheck check_uploaded(std::span<const GcsMissionItem> in, const LocalProjection& home,
                               const fc::MissionConfig& config, std::span<fc::MissionItem> out);

/// A short reason (at most 23 characters, for a 50-character STATUSTEXT).
std::string_view short_reason(const GcsMissionCheck& c);

/// The two mission slots: the active mission and the one being uploaded, and the local items
/// they are checked and flown as. Large (static storage).
class GcsMissionStore {
 public:
  std::span<const GcsMissionItem> active() const {
    return {slots_[active_].data(), counts_[active_]};
  }
  std::span<GcsMissionItem> staging() { return slots_[1 - active_]; }
  /// The staging slot's first `count` items become the mission.
  void commit(std::size_t count) {
    active_ = 1 - active_;
    counts_[active_] = count;
    ++generation_;
  }
  /// Bumped on every new mission (an upload or a clear): the caller then reloads.
  std::uint32_t generation() const { return generation_; }
  /// Room for a mission about home: the upload's check, then the flight's mission.
  std::span<fc::MissionItem> local() { return local_; }

 private:
  std::array<std::array<GcsMissionItem, kGcsMissionCapacity>, 2> slots_{};
  std::array<fc::MissionItem, kGcsMissionCapacity> local_{};
  std::array<std::size_t, 2> counts_{};
  std::size_t active_ = 0;
  std::uint32_t generation_ = 0;
};

/// What the server reports about the vehicle (the caller fills it each period).
struct GcsVehicle {
  std::uint64_t time_us = 0;                ///< the time telemetry is scheduled on
  const fc::VehicleState* state = nullptr;  ///< null before the first state
  LocalProjection::Fix fix{};               ///< the state's own lat/lon degE7, alt mm AMSL
  std::int32_t home_alt_mm = 0;             ///< home's alt mm AMSL
  float throttle = 0.0F;                    ///< [0, 1] as commanded
  bool armed = false;
  bool flight_started = false;  ///< states flow: parameters and the mission are in use
  fc::FlightMode mode = fc::FlightMode::Mission;  ///< the mode selected (PX4 main_state)
  fc::NavState nav = fc::NavState::Mission;
  std::uint8_t failsafe_causes = 0;
  std::uint16_t load_permille = 0;  ///< main loop
  std::uint16_t comm_errors = 0;    ///< parser errors (CRC, length), saturating
};

struct GcsStats {
  std::uint32_t param_values_sent = 0;
  std::uint32_t param_sets = 0;           ///< accepted
  std::uint32_t param_sets_rejected = 0;  ///< answered with the unchanged value
  std::uint32_t mission_uploads = 0;      ///< accepted
  std::uint32_t mission_rejects = 0;      ///< upload answered with an error code
  std::uint32_t mission_repeats = 0;      ///< items sent again (below the one requested): ignored
  std::uint32_t mission_dropped = 0;      ///< uploads unfinished when the flight started
  std::uint32_t mission_refused_at_start = 0;  ///< the flight's start refused the mission
  std::uint32_t mission_items_sent = 0;        ///< download
  std::uint32_t telemetry_sent = 0;
  std::uint32_t outbox_dropped = 0;  ///< frames that did not fit the outbox
  std::uint32_t ignored = 0;         ///< addressed elsewhere, or out of protocol
};

class GcsServer {
 public:
  static constexpr std::size_t kOutboxBytes = 1024;
  /// In flight PX4's serial rate (3 per cycle), so that a list leaves the lock-step's bytes small;
  /// before the flight as many as the outbox holds.
  static constexpr std::size_t kParamsPerService = 3;
  static constexpr std::size_t kParamsPerServiceOnGround = 20;
  /// An item not come within this is requested again (PX4's 250 ms), at most kMissionRetries
  /// times; then the transfer waits for the ground station (its own retries, a new count). No
  /// time-out drops it: before the flight the board's clock races ahead whenever the link is
  /// silent (an idle QEMU board sleeps, and virtual time jumps), so a time-out there would depend
  /// on the host's speed. The flight's start drops an unfinished upload instead (uploads are
  /// refused in flight).
  static constexpr std::uint64_t kMissionRetryUs = 250'000;
  static constexpr std::uint8_t kMissionRetries = 5;  ///< QGC's own retry count

  explicit GcsServer(GcsMissionStore& missions) : missions_(&missions) {}

  /// The parameters served and set (null: the parameter protocol answers nothing).
  void attach_params(fc::ParamStore* params) { params_ = params; }
  /// Checks a changed store as a whole (the application's configuration); returns the reason
  /// or an empty view. Null = no check beyond each parameter's range.
  using ConfigCheck = std::string_view (*)(const fc::ParamStore&);
  void set_config_check(ConfigCheck check) { config_check_ = check; }

  // `enc` is the link's encoder (one sequence for everything the vehicle sends).
  /// A frame of the ground-station protocols (true if it was one).
  bool handle(const fc::mavlink::Frame& f, fc::mavlink::FrameEncoder& enc);
  /// A COMMAND_LONG other than the HIL shutdown: its MAV_RESULT (the caller acks).
  fc::mavlink::MavResult on_command(const fc::mavlink::CommandLong& c,
                                    fc::mavlink::FrameEncoder& enc);
  /// A GCS HEARTBEAT: the telemetry streams start.
  void on_gcs_heartbeat() { gcs_seen_ = true; }

  /// Streams (parameter list, telemetry) and retries, into the outbox; `v` is this period's view.
  void service(const GcsVehicle& v, fc::mavlink::FrameEncoder& enc);

  /// The encoded frames waiting; the caller writes them and calls clear_outbox().
  std::span<const std::uint8_t> outbox() const { return {outbox_.data(), outbox_len_}; }
  void clear_outbox() { outbox_len_ = 0; }

  /// Requests for the application (each taken once).
  std::optional<fc::FlightMode> take_mode_request();
  std::optional<bool> take_arm_request();
  /// The flight's start refused the uploaded mission (PX4: no valid mission, so AUTO_MISSION is
  /// not available): from now on Mission is not selected and not armed (DENIED).
  void refuse_mission_start() {
    mission_refused_ = true;
    ++stats_.mission_refused_at_start;
    arm_request_.reset();  // one that came with the first state: the start disarms all the same
  }
  bool mission_refused() const { return mission_refused_; }

  bool gcs_seen() const { return gcs_seen_; }
  const GcsStats& stats() const { return stats_; }
  const GcsMissionStore& missions() const { return *missions_; }
  /// The heartbeat's base_mode and custom_mode for a nav state (PX4's px4_custom_mode).
  static std::uint32_t custom_mode(fc::NavState nav);
  static std::uint8_t base_mode(fc::NavState nav, bool armed);

 private:
  template <fc::mavlink::Message M>
  bool push(const M& m);
  void statustext(fc::mavlink::MavSeverity sev, std::string_view a, std::string_view b = {},
                  std::string_view c = {}, std::string_view d = {});
  bool addressed_to_us(std::uint8_t system, std::uint8_t component) const;
  void send_param(std::size_t index);
  void on_param_request_read(const fc::mavlink::Frame& f);
  void on_param_request_list(const fc::mavlink::Frame& f);
  void on_param_set(const fc::mavlink::Frame& f);
  void on_mission_count(const fc::mavlink::Frame& f);
  void on_mission_item(const fc::mavlink::Frame& f);
  void on_mission_request_list(const fc::mavlink::Frame& f);
  void on_mission_request(std::uint16_t seq, std::uint8_t type, std::uint8_t sys,
                          std::uint8_t comp);
  void on_mission_clear(const fc::mavlink::Frame& f);
  void mission_ack(fc::mavlink::MavMissionResult r, std::uint8_t type);
  void request_item(std::uint16_t seq);
  void reject_upload(const GcsMissionCheck& c);
  fc::MissionConfig mission_config() const;
  void send_telemetry(const GcsVehicle& v);

  fc::mavlink::FrameEncoder* encoder_ = nullptr;  ///< the caller's, for the call in progress
  GcsMissionStore* missions_;
  fc::ParamStore* params_ = nullptr;
  ConfigCheck config_check_ = nullptr;
  std::array<std::uint8_t, kOutboxBytes> outbox_{};
  std::size_t outbox_len_ = 0;
  GcsStats stats_{};
  /// The parameter list in progress: next index to send (none = not streaming).
  std::optional<std::size_t> param_next_;
  /// The upload in progress.
  bool uploading_ = false;
  std::uint16_t upload_count_ = 0;
  std::uint16_t upload_next_ = 0;
  std::uint8_t peer_system_ = 0;
  std::uint8_t peer_component_ = 0;
  std::uint64_t upload_request_us_ = 0;  ///< the last request went out
  std::uint8_t upload_retries_ = 0;      ///< requests sent again for upload_next_
  std::uint64_t now_us_ = 0;             ///< the last service()'s time (retries run on it)
  bool flight_started_ = false;
  bool on_ground_ = true;
  fc::FlightMode mode_ = fc::FlightMode::Mission;
  bool mission_refused_ = false;
  std::optional<fc::FlightMode> mode_request_;
  std::optional<bool> arm_request_;
  bool gcs_seen_ = false;
  // Telemetry schedule (next due times on the caller's clock).
  std::uint64_t next_sys_us_ = 0;
  std::uint64_t next_att_us_ = 0;
  std::uint64_t next_pos_us_ = 0;
  std::uint64_t next_hud_us_ = 0;
  bool telemetry_started_ = false;
};

}  // namespace fw
