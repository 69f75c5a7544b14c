// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "shared/control/landing_config.hpp"
#include "shared/core/mission_item.hpp"

namespace fc {

/// PX4 mission_block: a loiter counts as reached within 1.2 times its radius (or L1's switch
/// distance, if larger); the mission's loiter items and the failsafe recovery's loiters alike.
inline constexpr float kLoiterAcceptanceFactor = 1.2F;

/// Navigator settings, SI units (PX4 v1.10 fixed-wing defaults).
struct MissionConfig {
  float acceptance_radius_m = 10.0F;   ///< NAV_ACC_RAD (fixed-wing default)
  float loiter_radius_m = 50.0F;       ///< NAV_LOITER_RAD
  float alt_acceptance_m = 10.0F;      ///< NAV_FW_ALT_RAD
  float alt_acceptance_land_m = 5.0F;  ///< NAV_FW_ALTL_RAD: for the waypoint before a landing
  float takeoff_alt_m = 25.0F;  ///< MIS_TAKEOFF_ALT (fixed-wing default), minimum take-off height
  float rtl_return_alt_m = 100.0F;   ///< RTL_RETURN_ALT, above home (rc.fw_defaults)
  float rtl_descend_alt_m = 100.0F;  ///< RTL_DESCEND_ALT, loiter height over home (rc.fw_defaults)
  LandingConfig landing;             ///< FW_LND_*: the landing slope the feasibility check uses
  /// FW_P_LIM_MAX: a take-off item's minimum pitch above it could not be flown (refused)
  float pitch_max_rad = 0.78539816F;
};

/// How the position controller must fly the current setpoint (PX4's position_setpoint types).
enum class SetpointType : std::uint8_t { Position, Loiter, Takeoff, Land };

/// One position setpoint in the home frame.
struct PositionSetpoint {
  SetpointType type = SetpointType::Position;
  Eigen::Vector2f ne = Eigen::Vector2f::Zero();  ///< north/east from home, m
  float alt_m = 0.0F;                            ///< above home, m
  float loiter_radius_m = 50.0F;                 ///< > 0, m
  int loiter_direction = 1;                      ///< +1 clockwise seen from above, -1 counter
  bool valid = false;
};

/// The line being flown: from `previous` (A) to `current` (B).
struct SetpointPair {
  PositionSetpoint previous;
  PositionSetpoint current;
};

/// Mission phases, for the application and the log.
enum class MissionPhase : std::uint8_t {
  Takeoff,     ///< climbing to the take-off height (explicit item or inserted MIS_TAKEOFF_ALT)
  Items,       ///< flying waypoints / loiter items
  RtlClimb,    ///< RTL: loitering up to RTL_RETURN_ALT where RTL began
  RtlReturn,   ///< RTL: flying home at the return height
  RtlDescend,  ///< RTL: loitering over home down to RTL_DESCEND_ALT
  Hold,        ///< finished: loitering (over home after RTL, else at the last item)
  Land,        ///< NAV_LAND: approach on the landing slope, flare, touchdown
};

std::string_view to_string(MissionPhase p);

/// Why a mission was rejected.
enum class MissionError : std::uint8_t {
  None,
  TooLong,             ///< more than MissionController::kMaxItems
  NotFinite,           ///< a position, altitude, radius or time is NaN or infinite
  UnsupportedCommand,  ///< a number that is not a MissionCommand we fly
  BadRadius,           ///< acceptance radius < 0, or |loiter radius| not 0 nor in [25, 1000] m
  BadTime,             ///< loiter time < 0
  BadAltitude,         ///< altitude below 0 m above home, or a NAV_LAND above 0.1 m
  LandNoApproach,      ///< NAV_LAND without a waypoint before it (the approach line's start)
  LandApproach,        ///< the item before NAV_LAND is too close, too low or above the slope
  AfterLand,           ///< an item after NAV_LAND (the flight ends at touchdown)
  JumpTarget,          ///< DO_JUMP to an index that is not an item of the mission
  JumpLoop,            ///< DO_JUMP back to itself, or back over no item that is flown
  JumpToLand,          ///< DO_JUMP onto NAV_LAND (its approach is checked from the item before)
  TooManyJumps,        ///< more than MissionController::kMaxJumps DO_JUMP items
  BadPitch,            ///< take-off pitch < 0 or above FW_P_LIM_MAX
};

std::string_view to_string(MissionError e);

/// Result of a mission check: the first offending item, if any.
struct MissionCheck {
  MissionError error = MissionError::None;
  std::size_t index = 0;
  bool ok() const { return error == MissionError::None; }
};

/// Checks every item; nothing is flown from a rejected mission. A NAV_LAND's altitude is the ground
/// at the landing point (as PX4 v1.10 takes it): over the flat simulated ground it must be 0 m
/// above home (0.1 m tolerance). A landing is checked as PX4 v1.10's
/// mission feasibility checker does, against config.landing's slope: the item before NAV_LAND has
/// a position, is farther than the flare length from it, higher than it, and no higher than the
/// landing slope at its distance + 1 m.
MissionCheck check_mission(std::span<const MissionItem> items, const MissionConfig& config = {});

/// The reason of a failed check for a user: to_string(check.error), or what a NAV_LAND above the
/// ground means (it shares BadAltitude, MAVLink's INVALID_PARAM7, with an item below home).
std::string_view mission_check_reason(std::span<const MissionItem> items,
                                      const MissionCheck& check);

/// Where the mission goes on from item i: the item itself if it is flown, else the next one flown.
struct NextItem {
  std::size_t index = 0;  ///< items.size(): the end of the mission
  bool gave_up = false;   ///< more than MissionController::kMaxJumpsFollowed jumps were followed
};

/// PX4 v1.10's Mission::read_mission_item from item i: a DO_CHANGE_SPEED is passed, its airspeed
/// (> 0) into airspeed_m_s; a DO_JUMP jumps to its target while its count (jump_counts, one per
/// DO_JUMP in list order) is below its repeat count, counting one, else the list goes on after it.
/// The host tools unroll a plan's path with it, the mission controller flies it.
NextItem next_flown_item(std::span<const MissionItem> items, std::size_t i,
                         std::span<std::uint16_t> jump_counts, float& airspeed_m_s);

/// Mission logic after PX4 v1.10's navigator for fixed wings: take-off (3-D distance within
/// max(NAV_ACC_RAD, L1 switch distance)), waypoints with acceptance radius max(item or
/// NAV_ACC_RAD, L1 switch distance) and NAV_FW_ALT_RAD (flown as a climb/descent loiter when more
/// than 20 m off in height within 100 m), loiter items (3-D distance within max(1.2 R, L1 switch
/// distance)), loiter time, return to launch, and a final loiter.
/// A mission that does not start with Takeoff gets one inserted (over home, MIS_TAKEOFF_ALT).
/// DO_JUMP as PX4 v1.10's Mission::read_mission_item: each DO_JUMP counts the jumps it made; while
/// fewer than its repeat count it jumps to its target (and counts one), then the mission goes on
/// with the item after it. Counts start at 0 with every load(). Following more than
/// kMaxJumpsFollowed jumps from one flown item to the next ends the mission (PX4: "DO JUMP is
/// cycling, giving up"), with a hold at the last setpoint; jumps_gave_up() says so.
/// NAV_LAND gives a Land setpoint on the line from the previous item; the position controller flies
/// the approach, flare and touchdown, and the item is never "reached" in the air.
class MissionController {
 public:
  static constexpr std::size_t kMaxItems = 1024;
  static constexpr float kMinLoiterRadius = 25.0F;    ///< m, as NAV_LOITER_RAD's bounds
  static constexpr float kMaxLoiterRadius = 1000.0F;  ///< m
  /// DO_JUMP items a mission may have (each keeps its count here, PX4 keeps it in the item).
  static constexpr std::size_t kMaxJumps = 32;
  /// PX4 v1.10 follows at most 10 jumps while looking for the next item to fly.
  static constexpr int kMaxJumpsFollowed = 10;

  explicit MissionController(const MissionConfig& config = {});
  void configure(const MissionConfig& config);

  /// Validates and (re)starts the mission at its first item. The span must outlive the controller.
  /// A rejected mission changes nothing. An empty mission means: take off, then hold over home.
  MissionCheck load(std::span<const MissionItem> items);

  /// Leaves the mission and returns home (as an RTL item would); resume_mission() goes back.
  void command_rtl(const Eigen::Vector2f& pos_ne, float alt_m);
  /// Loiters at the aircraft's position and height, NAV_LOITER_RAD (PX4 AUTO_LOITER, a failsafe's
  /// hold). resume_mission() goes back to what was being flown.
  void command_hold(const Eigen::Vector2f& pos_ne, float alt_m);
  /// PX4 AUTO_LAND for a fixed wing: a landing point where the aircraft is, at home's height (the
  /// flat ground), with no approach line, so the position controller holds the heading and descends
  /// to the flare. resume_mission() goes back to what was being flown.
  void command_land(const Eigen::Vector2f& pos_ne);
  /// Ends a commanded hold, landing or return: the item being flown starts again from the
  /// aircraft's position (the take-off, the mission's own return or the final loiter go on as they
  /// were). Nothing to do without one.
  void resume_mission(const Eigen::Vector2f& pos_ne, float alt_m);

  /// One navigator step: checks acceptance of the current setpoint, advances, returns the pair.
  /// switch_distance_m: L1's switch distance (the position controller's acceptance radius).
  const SetpointPair& update(const Eigen::Vector2f& pos_ne, float alt_m, float switch_distance_m,
                             float dt_s);

  const SetpointPair& setpoints() const { return sp_; }
  MissionPhase phase() const { return phase_; }
  std::size_t current_index() const { return index_; }  ///< item being flown (clamped to size-1)
  /// The mission's own end was reached (its final hold), also while a commanded hold interrupts
  /// that end; a commanded hold during the mission is not its end.
  bool finished() const {
    return commanded_hold_ ? held_phase_ == MissionPhase::Hold : phase_ == MissionPhase::Hold;
  }
  float acceptance_radius() const { return acceptance_radius_m_; }  ///< m, horizontal, last step
  float distance_to_current() const { return distance_m_; }         ///< m, horizontal, last step
  float loiter_time_left() const { return loiter_time_left_s_; }    ///< s, LoiterTime items
  /// Counts the landings started (a NAV_LAND item, command_land(), a landing resumed): each one
  /// starts with none of the previous one's latched decisions.
  std::uint32_t land_sequence() const { return land_sequence_; }
  /// The mission's airspeed setpoint from its last DO_CHANGE_SPEED, m/s; 0 = none (FW_AIRSPD_TRIM).
  /// Flown on the mission's items only (a return, a hold or a landing fly their own speeds).
  float cruise_airspeed() const {
    return phase_ == MissionPhase::Items ? cruise_airspeed_m_s_ : 0.0F;
  }
  /// The jumps taken by the DO_JUMP at item `index` so far (0 for any other item).
  std::uint16_t jump_count(std::size_t index) const;
  /// The mission ended because its jumps cycled without an item to fly between them.
  bool jumps_gave_up() const { return jumps_gave_up_; }
  /// The climbout's minimum pitch of the take-off being flown, rad: the mission's NAV_TAKEOFF
  /// param 1 (0 for an inserted take-off); the position controller flies at least max(this,
  /// FW_TKO_PITCH_MIN).
  float takeoff_pitch_min() const { return takeoff_pitch_rad_; }

 private:
  /// from_ne: start of the next line (the item just reached); pos/alt: the aircraft (for RTL).
  void start_item(std::size_t i, const Eigen::Vector2f& from_ne, const Eigen::Vector2f& pos_ne,
                  float alt_m);
  void start_takeoff();
  void start_rtl(const Eigen::Vector2f& pos_ne, float alt_m);
  void start_hold(const PositionSetpoint& at);
  /// Inline (called from start_item alone): the item switch writes the setpoint in place.
  [[gnu::always_inline]] inline PositionSetpoint setpoint_of(const MissionItem& item) const;
  int loiter_direction_of(const MissionItem& item) const;

  MissionConfig config_;
  std::span<const MissionItem> items_;
  SetpointPair sp_;
  MissionPhase phase_ = MissionPhase::Takeoff;
  std::size_t index_ = 0;
  bool takeoff_inserted_ = true;  ///< the take-off being flown is not an item of the list
  bool loiter_reached_ = false;   ///< LoiterTime: the circle was reached, the clock runs
  float loiter_time_left_s_ = 0.0F;
  float rtl_alt_m_ = 0.0F;
  float acceptance_radius_m_ = 0.0F;
  float distance_m_ = 0.0F;
  std::uint32_t land_sequence_ = 0;
  float cruise_airspeed_m_s_ = 0.0F;  ///< m/s, 0 = no DO_CHANGE_SPEED yet
  float takeoff_pitch_rad_ = 0.0F;
  std::array<std::uint16_t, kMaxJumps> jump_counts_{};  ///< by DO_JUMP ordinal in the list
  bool jumps_gave_up_ = false;
  /// in a hold or landing of command_hold/land(), not the mission's own
  bool commanded_hold_ = false;
  bool commanded_rtl_ = false;  ///< in a return of command_rtl(), not the mission's own
  /// what command_hold/land/rtl() interrupted
  MissionPhase held_phase_ = MissionPhase::Takeoff;
  SetpointPair held_sp_;
};

}  // namespace fc
