// SPDX-License-Identifier: MIT
#include "shared/control/mission_controller.hpp"

#include <algorithm>
#include <cmath>

#include "shared/core/fast_min_max.hpp"

namespace fc {
namespace {

/// PX4 fixed-wing rule: a waypoint still this far below/above, this close, is flown as a loiter.
constexpr float kClimbLoiterAltError = 20.0F;   ///< m
constexpr float kClimbLoiterDistance = 100.0F;  ///< m, horizontal
/// A NAV_LAND this close above home is on the ground (a plan's AMSL altitudes are rounded).
constexpr float kLandGroundTolerance = 0.1F;  ///< m

bool finite_item(const MissionItem& it) {
  return std::isfinite(it.north_m) && std::isfinite(it.east_m) && std::isfinite(it.alt_m) &&
         std::isfinite(it.acceptance_radius_m) && std::isfinite(it.loiter_radius_m) &&
         std::isfinite(it.loiter_time_s) && std::isfinite(it.speed_m_s);
}

bool next_is_land(std::span<const MissionItem> items, std::size_t i) {
  return i + 1 < items.size() && items[i + 1].command == MissionCommand::Land;
}

bool is_loiter(MissionCommand c) {
  return c == MissionCommand::LoiterUnlimited || c == MissionCommand::LoiterTime;
}

/// Which of the mission's DO_JUMPs item i is (its counter's slot).
std::size_t jump_ordinal(std::span<const MissionItem> items, std::size_t i) {
  std::size_t n = 0;
  for (std::size_t k = 0; k < i; ++k) n += items[k].command == MissionCommand::DoJump ? 1U : 0U;
  return n;
}

}  // namespace

std::string_view to_string(MissionPhase p) {
  switch (p) {
    case MissionPhase::Takeoff:
      return "takeoff";
    case MissionPhase::Items:
      return "mission";
    case MissionPhase::RtlClimb:
      return "rtl-climb";
    case MissionPhase::RtlReturn:
      return "rtl-return";
    case MissionPhase::RtlDescend:
      return "rtl-descend";
    case MissionPhase::Hold:
      return "hold";
    case MissionPhase::Land:
      return "land";
  }
  return "unknown";
}

std::string_view to_string(MissionError e) {
  switch (e) {
    case MissionError::None:
      return "ok";
    case MissionError::TooLong:
      return "too many mission items";
    case MissionError::NotFinite:
      return "position, altitude, radius or time is not a finite number";
    case MissionError::UnsupportedCommand:
      return "command not supported";
    case MissionError::BadRadius:
      return "acceptance radius < 0 or loiter radius not 0 nor in [25, 1000] m";
    case MissionError::BadTime:
      return "loiter time < 0";
    case MissionError::BadAltitude:
      return "altitude below home";
    case MissionError::LandNoApproach:
      return "NAV_LAND needs a waypoint before it (the start of the approach line)";
    case MissionError::LandApproach:
      return "the item before NAV_LAND must be farther than the flare length, higher than the "
             "landing and no higher than the landing slope + 1 m (adjust landing approach)";
    case MissionError::AfterLand:
      return "items after NAV_LAND are not flown (the flight ends at touchdown)";
    case MissionError::JumpTarget:
      return "DO_JUMP's target is not an item of the mission";
    case MissionError::JumpLoop:
      return "DO_JUMP back to itself or back over no item that is flown: the loop flies nothing";
    case MissionError::JumpToLand:
      return "DO_JUMP onto NAV_LAND: the landing approach is checked from the item before it";
    case MissionError::TooManyJumps:
      return "more than 32 DO_JUMP items";
    case MissionError::BadPitch:
      return "take-off pitch (param 1) < 0 deg or above FW_P_LIM_MAX";
  }
  return "unknown error";
}

std::string_view mission_check_reason(std::span<const MissionItem> items,
                                      const MissionCheck& check) {
  if (check.error == MissionError::BadAltitude && check.index < items.size() &&
      items[check.index].command == MissionCommand::Land && items[check.index].alt_m > 0.0F) {
    return "NAV_LAND above the ground: its altitude is the ground's at the landing point, 0 m "
           "above home over the flat simulated ground (a landing higher up would level off in "
           "the air)";
  }
  return to_string(check.error);
}

MissionCheck check_mission(std::span<const MissionItem> items, const MissionConfig& config) {
  if (items.size() > MissionController::kMaxItems)
    return {MissionError::TooLong, MissionController::kMaxItems};
  for (std::size_t i = 0; i < items.size(); ++i) {
    const MissionItem& it = items[i];
    switch (it.command) {
      case MissionCommand::Waypoint:
      case MissionCommand::LoiterUnlimited:
      case MissionCommand::LoiterTime:
      case MissionCommand::ReturnToLaunch:
      case MissionCommand::Takeoff:
      case MissionCommand::Land:
      case MissionCommand::ChangeSpeed:
      case MissionCommand::DoJump:
        break;
      default:
        return {MissionError::UnsupportedCommand, i};
    }
    if (i > 0 && items[i - 1].command == MissionCommand::Land) return {MissionError::AfterLand, i};
    if (!finite_item(it)) return {MissionError::NotFinite, i};
    const float r = std::fabs(it.loiter_radius_m);
    if (it.acceptance_radius_m < 0.0F || (r != 0.0F && (r < MissionController::kMinLoiterRadius ||
                                                        r > MissionController::kMaxLoiterRadius))) {
      return {MissionError::BadRadius, i};
    }
    if (it.loiter_time_s < 0.0F) return {MissionError::BadTime, i};
    if (it.command != MissionCommand::ReturnToLaunch && is_flown(it.command) && it.alt_m < 0.0F)
      return {MissionError::BadAltitude, i};
    if (it.command == MissionCommand::Takeoff &&
        (!std::isfinite(it.takeoff_pitch_rad) || it.takeoff_pitch_rad < 0.0F ||
         it.takeoff_pitch_rad > config.pitch_max_rad))
      return {MissionError::BadPitch, i};
    if (it.command == MissionCommand::DoJump) {
      if (jump_ordinal(items, i) >= MissionController::kMaxJumps)
        return {MissionError::TooManyJumps, i};
      // PX4 v1.10 takes any target at upload and ends the mission in flight on one out of range
      // ("Mission item index out of bound"); refused here, with the loops that fly nothing.
      const std::size_t t = it.jump_target;
      if (t >= items.size()) return {MissionError::JumpTarget, i};
      if (items[t].command == MissionCommand::Land) return {MissionError::JumpToLand, i};
      if (t <= i) {
        bool flies = false;
        for (std::size_t k = t; k < i; ++k) flies = flies || is_flown(items[k].command);
        if (!flies) return {MissionError::JumpLoop, i};
      }
    }
    if (it.command == MissionCommand::Land) {
      // PX4 v1.10 takes the item's altitude for the ground at the landing point (FW_LND_USETER
      // 0): the flare aims at it and ends there, so a landing above the simulated ground would
      // level off in the air and never touch down.
      if (it.alt_m > kLandGroundTolerance) return {MissionError::BadAltitude, i};
      if (i == 0 || items[i - 1].command == MissionCommand::ReturnToLaunch ||
          !is_flown(items[i - 1].command))
        return {MissionError::LandNoApproach, i};
      // mission_feasibility_checker: the approach must start outside the flare, above the
      // landing, and on or below the slope (1 m margin).
      const MissionItem& prev = items[i - 1];
      const LandingSlope slope = config.landing.slope();
      const float d = std::hypot(prev.north_m - it.north_m, prev.east_m - it.east_m);
      const float dh = prev.alt_m - it.alt_m;
      if (!(d > slope.flare_length_m()) || !(dh > 0.0F) || dh > slope.slope_altitude(d) + 1.0F)
        return {MissionError::LandApproach, i};
    }
  }
  return {};
}

NextItem next_flown_item(std::span<const MissionItem> items, std::size_t i,
                         std::span<std::uint16_t> jump_counts, float& airspeed_m_s) {
  // DO_CHANGE_SPEED (PX4 v1.10): done as soon as it is reached; the airspeed setpoint holds for
  // the rest of the mission (param 1's speed type is not used by a fixed wing; <= 0: no change).
  // DO_JUMP (Mission::read_mission_item): jumps while its count is below its repeat count, then
  // the mission goes on after it; more than 10 jumps before an item to fly: the mission ends.
  int jumps_followed = 0;
  while (i < items.size() && !is_flown(items[i].command)) {
    const MissionItem& it = items[i];
    if (it.command == MissionCommand::ChangeSpeed) {
      if (it.speed_m_s > 0.0F) airspeed_m_s = it.speed_m_s;
      ++i;
      continue;
    }
    if (++jumps_followed > MissionController::kMaxJumpsFollowed) return {items.size(), true};
    const std::size_t slot = jump_ordinal(items, i);
    if (slot < jump_counts.size() && jump_counts[slot] < it.jump_repeat) {
      ++jump_counts[slot];
      i = it.jump_target;
    } else {
      ++i;
    }
  }
  return {i, false};
}

std::uint16_t MissionController::jump_count(std::size_t index) const {
  if (index >= items_.size() || items_[index].command != MissionCommand::DoJump) return 0;
  return jump_counts_[jump_ordinal(items_, index)];
}

MissionController::MissionController(const MissionConfig& config) : config_(config) {
  start_takeoff();
}

void MissionController::configure(const MissionConfig& config) {
  config_ = config;
}

MissionCheck MissionController::load(std::span<const MissionItem> items) {
  const MissionCheck check = check_mission(items, config_);
  if (!check.ok()) return check;
  items_ = items;
  cruise_airspeed_m_s_ = 0.0F;  // PX4: a new mission starts without a speed change
  jump_counts_.fill(0);         // PX4: the upload stores every DO_JUMP with no jumps made
  jumps_gave_up_ = false;
  start_takeoff();
  return check;
}

void MissionController::start_takeoff() {
  phase_ = MissionPhase::Takeoff;
  index_ = 0;
  loiter_reached_ = false;
  loiter_time_left_s_ = 0.0F;
  takeoff_inserted_ = items_.empty() || items_[0].command != MissionCommand::Takeoff;
  takeoff_pitch_rad_ = takeoff_inserted_ ? 0.0F : items_[0].takeoff_pitch_rad;
  // The line from home to the take-off point gives the climb direction; a take-off at home
  // leaves the direction to the position controller (launch heading).
  sp_.previous = PositionSetpoint{};
  sp_.previous.valid = true;
  sp_.current = PositionSetpoint{};
  sp_.current.type = SetpointType::Takeoff;
  sp_.current.valid = true;
  sp_.current.alt_m = config_.takeoff_alt_m;
  sp_.current.loiter_radius_m = config_.loiter_radius_m;
  if (!takeoff_inserted_) {
    sp_.current.ne = Eigen::Vector2f(items_[0].north_m, items_[0].east_m);
    sp_.current.alt_m =
        std::max(items_[0].alt_m, config_.takeoff_alt_m);  // MIS_TAKEOFF_ALT is a floor
  }
}

int MissionController::loiter_direction_of(const MissionItem& item) const {
  return item.loiter_radius_m < 0.0F ? -1 : 1;
}

inline PositionSetpoint MissionController::setpoint_of(const MissionItem& item) const {
  PositionSetpoint sp;
  sp.type = is_loiter(item.command)                ? SetpointType::Loiter
            : item.command == MissionCommand::Land ? SetpointType::Land
                                                   : SetpointType::Position;
  sp.ne = Eigen::Vector2f(item.north_m, item.east_m);
  sp.alt_m = item.alt_m;
  sp.loiter_radius_m =
      item.loiter_radius_m != 0.0F ? std::fabs(item.loiter_radius_m) : config_.loiter_radius_m;
  sp.loiter_direction = loiter_direction_of(item);
  sp.valid = true;
  return sp;
}

void MissionController::start_item(std::size_t i, const Eigen::Vector2f& from_ne,
                                   const Eigen::Vector2f& pos_ne, float alt_m) {
  // The usual switch is to an item that is flown: no DO_* item to step through, no call.
  const NextItem next = i < items_.size() && is_flown(items_[i].command)
                            ? NextItem{i, false}
                            : next_flown_item(items_, i, jump_counts_, cruise_airspeed_m_s_);
  i = next.index;
  jumps_gave_up_ = jumps_gave_up_ || next.gave_up;
  index_ = i;
  loiter_reached_ = false;
  loiter_time_left_s_ = 0.0F;
  if (i >= items_.size()) {
    // End of the list: PX4 loiters at the last position setpoint.
    index_ = items_.empty() ? 0 : items_.size() - 1;
    start_hold(sp_.current);
    return;
  }
  const MissionItem& it = items_[i];
  if (it.command == MissionCommand::ReturnToLaunch) {
    start_rtl(pos_ne, alt_m);  // RTL starts where the aircraft is
    return;
  }
  phase_ = it.command == MissionCommand::Land ? MissionPhase::Land : MissionPhase::Items;
  if (it.command == MissionCommand::Land) ++land_sequence_;
  sp_.previous = sp_.current;
  sp_.previous.ne = from_ne;
  sp_.current = setpoint_of(it);
  if (it.command == MissionCommand::LoiterTime) loiter_time_left_s_ = it.loiter_time_s;
}

void MissionController::start_rtl(const Eigen::Vector2f& pos_ne, float alt_m) {
  loiter_reached_ = false;
  loiter_time_left_s_ = 0.0F;
  // Return at RTL_RETURN_ALT, or higher if already higher (PX4: never descend before home).
  rtl_alt_m_ = std::max(config_.rtl_return_alt_m, alt_m);
  sp_.previous = sp_.current;
  sp_.previous.ne = pos_ne;
  sp_.previous.valid = true;
  PositionSetpoint sp;
  sp.valid = true;
  sp.alt_m = rtl_alt_m_;
  sp.loiter_radius_m = config_.loiter_radius_m;
  if (alt_m < rtl_alt_m_ - config_.alt_acceptance_m) {
    phase_ = MissionPhase::RtlClimb;  // climb in circles where RTL began
    sp.type = SetpointType::Loiter;
    sp.ne = pos_ne;
  } else {
    phase_ = MissionPhase::RtlReturn;
    sp.type = SetpointType::Position;
    sp.ne = Eigen::Vector2f::Zero();
  }
  sp_.current = sp;
}

void MissionController::start_hold(const PositionSetpoint& at) {
  const PositionSetpoint hold = at;  // `at` may alias sp_.current
  phase_ = MissionPhase::Hold;
  loiter_time_left_s_ = 0.0F;
  sp_.previous = sp_.current;
  sp_.current = hold;
  sp_.current.type = SetpointType::Loiter;
  sp_.current.valid = true;
}

void MissionController::command_hold(const Eigen::Vector2f& pos_ne, float alt_m) {
  if (!commanded_hold_ && !commanded_rtl_) {
    held_phase_ = phase_;
    held_sp_ = sp_;
  }
  commanded_hold_ = true;
  commanded_rtl_ = false;
  PositionSetpoint at;
  at.ne = pos_ne;
  at.alt_m = alt_m;
  at.loiter_radius_m = config_.loiter_radius_m;
  start_hold(at);
}

void MissionController::command_land(const Eigen::Vector2f& pos_ne) {
  if (!commanded_hold_ && !commanded_rtl_) {
    held_phase_ = phase_;
    held_sp_ = sp_;
  }
  commanded_hold_ = true;
  commanded_rtl_ = false;
  phase_ = MissionPhase::Land;
  ++land_sequence_;
  loiter_time_left_s_ = 0.0F;
  sp_.previous = PositionSetpoint{};  // invalid: no approach line
  sp_.current = PositionSetpoint{};
  sp_.current.type = SetpointType::Land;
  sp_.current.ne = pos_ne;
  sp_.current.alt_m = 0.0F;
  sp_.current.loiter_radius_m = config_.loiter_radius_m;
  sp_.current.valid = true;
}

void MissionController::resume_mission(const Eigen::Vector2f& pos_ne, float alt_m) {
  if (!commanded_hold_ && !commanded_rtl_) return;
  commanded_hold_ = false;
  commanded_rtl_ = false;
  if (held_phase_ == MissionPhase::Items || held_phase_ == MissionPhase::Land) {
    sp_.current = held_sp_.current;
    start_item(index_, pos_ne, pos_ne, alt_m);
    // The line starts where the aircraft is, at its height (PX4: the hold's setpoint becomes the
    // previous one): a resumed landing holds that height until it meets the slope, instead of
    // taking the landing point's own altitude as the height to hold.
    sp_.previous.alt_m = alt_m;
    sp_.previous.valid = true;
    return;
  }
  phase_ = held_phase_;
  sp_ = held_sp_;
}

void MissionController::command_rtl(const Eigen::Vector2f& pos_ne, float alt_m) {
  if (phase_ == MissionPhase::RtlClimb || phase_ == MissionPhase::RtlReturn ||
      phase_ == MissionPhase::RtlDescend) {
    return;  // already returning (the mission's own return item, or a commanded one)
  }
  // PX4: a failsafe's return switches the mode to RTL; switching back to Mission goes on with
  // the mission where it was left, so the interrupted item is kept as a hold keeps it.
  if (!commanded_hold_ && !commanded_rtl_) {
    held_phase_ = phase_;
    held_sp_ = sp_;
  }
  commanded_hold_ = false;
  commanded_rtl_ = true;
  start_rtl(pos_ne, alt_m);
}

const SetpointPair& MissionController::update(const Eigen::Vector2f& pos_ne, float alt_m,
                                              float switch_distance_m, float dt_s) {
  PositionSetpoint& cur = sp_.current;
  distance_m_ = (pos_ne - cur.ne).norm();
  const float alt_err = std::fabs(alt_m - cur.alt_m);
  // Only the take-off and the loiters are accepted on the 3-D distance: the waypoints (most of
  // the updates) do not pay for it.
  const auto distance_3d = [&] { return std::sqrt(distance_m_ * distance_m_ + alt_err * alt_err); };

  switch (phase_) {
    case MissionPhase::Takeoff: {
      // PX4 (mission_block): 3-D distance within max(NAV_ACC_RAD, L1 switch distance) and height
      // error within NAV_FW_ALT_RAD; the next leg starts at the take-off point. A take-off over
      // home is flown on the launch heading instead of towards a point, so it is accepted on
      // height alone (it would otherwise have to turn back to home).
      const bool at_home = (cur.ne - sp_.previous.ne).norm() < 1.0F;
      if (at_home) {
        acceptance_radius_m_ = 0.0F;
        if (alt_m >= cur.alt_m - config_.alt_acceptance_m) {
          start_item(takeoff_inserted_ ? 0 : 1, cur.ne, pos_ne, alt_m);
        }
      } else {
        acceptance_radius_m_ = fast_max(config_.acceptance_radius_m, switch_distance_m);
        if (distance_3d() <= acceptance_radius_m_ && alt_err <= config_.alt_acceptance_m) {
          start_item(takeoff_inserted_ ? 0 : 1, cur.ne, pos_ne, alt_m);
        }
      }
      break;
    }

    case MissionPhase::Items: {
      const MissionItem& it = items_[index_];
      bool reached = false;
      if (is_loiter(it.command)) {
        // PX4: 3-D distance within max(1.2 R, L1 switch distance), height within NAV_FW_ALT_RAD.
        acceptance_radius_m_ =
            fast_max(kLoiterAcceptanceFactor * cur.loiter_radius_m, switch_distance_m);
        if (!loiter_reached_) {
          loiter_reached_ =
              distance_3d() <= acceptance_radius_m_ && alt_err <= config_.alt_acceptance_m;
        } else if (it.command == MissionCommand::LoiterTime) {
          loiter_time_left_s_ = fast_max(loiter_time_left_s_ - dt_s, 0.0F);
          reached = loiter_time_left_s_ <= 0.0F;
        }
        // LoiterUnlimited: circles until the operator intervenes (RTL or a new mission).
      } else {
        const float item_radius =
            it.acceptance_radius_m > 0.0F ? it.acceptance_radius_m : config_.acceptance_radius_m;
        acceptance_radius_m_ = fast_max(item_radius, switch_distance_m);
        // PX4: the waypoint before a landing is reached closer in height (NAV_FW_ALTL_RAD).
        const float alt_acc =
            next_is_land(items_, index_) ? config_.alt_acceptance_land_m : config_.alt_acceptance_m;
        reached = distance_m_ <= acceptance_radius_m_ && alt_err <= alt_acc;
        // PX4 fixed-wing rule: within 100 m but more than 20 m off in height, climb or descend in
        // a NAV_LOITER_RAD clockwise loiter around the waypoint until it is reached.
        if (!reached && cur.type == SetpointType::Position && distance_m_ < kClimbLoiterDistance &&
            alt_err > kClimbLoiterAltError) {
          cur.type = SetpointType::Loiter;
          cur.loiter_radius_m = config_.loiter_radius_m;
          cur.loiter_direction = 1;
        }
      }
      if (reached) start_item(index_ + 1, cur.ne, pos_ne, alt_m);
      break;
    }

    case MissionPhase::RtlClimb:
      acceptance_radius_m_ = kLoiterAcceptanceFactor * cur.loiter_radius_m;
      if (alt_err <= config_.alt_acceptance_m) {
        sp_.previous = sp_.current;
        sp_.previous.ne = pos_ne;
        sp_.current.type = SetpointType::Position;
        sp_.current.ne = Eigen::Vector2f::Zero();
        phase_ = MissionPhase::RtlReturn;
      }
      break;

    case MissionPhase::RtlReturn:
      acceptance_radius_m_ = fast_max(config_.acceptance_radius_m, switch_distance_m);
      if (distance_m_ <= acceptance_radius_m_) {
        // Over home: loiter down to RTL_DESCEND_ALT.
        sp_.previous = sp_.current;
        sp_.current.type = SetpointType::Loiter;
        sp_.current.alt_m = config_.rtl_descend_alt_m;
        sp_.current.loiter_radius_m = config_.loiter_radius_m;
        sp_.current.loiter_direction = 1;
        phase_ = MissionPhase::RtlDescend;
      }
      break;

    case MissionPhase::RtlDescend:
      acceptance_radius_m_ = kLoiterAcceptanceFactor * cur.loiter_radius_m;
      if (alt_err <= config_.alt_acceptance_m) start_hold(sp_.current);
      break;

    case MissionPhase::Hold:
      acceptance_radius_m_ = kLoiterAcceptanceFactor * cur.loiter_radius_m;
      break;

    case MissionPhase::Land:
      // Reached on the ground (PX4: when the land detector says landed), never in the air.
      acceptance_radius_m_ = 0.0F;
      break;
  }
  return sp_;
}

}  // namespace fc
