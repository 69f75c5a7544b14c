// SPDX-License-Identifier: MIT
#include "shared/failsafe/failsafe.hpp"

namespace fc {
namespace {

/// More than `timeout_us` since `last_us` (a clock that went back counts as no time passed).
constexpr bool older_than(std::uint64_t now_us, std::uint64_t last_us, std::uint32_t timeout_us) {
  return now_us > last_us && now_us - last_us > timeout_us;
}

}  // namespace

NavState nominal(FlightMode m) {
  switch (m) {
    case FlightMode::Stabilized:
      return NavState::Stabilized;
    case FlightMode::Mission:
      return NavState::Mission;
    case FlightMode::Hold:
      return NavState::Hold;
    case FlightMode::Return:
      return NavState::Return;
    case FlightMode::Land:
      return NavState::Land;
  }
  return NavState::Mission;
}

NavState Failsafe::update(const FailsafeInput& in) {
  std::uint8_t causes = 0;
  // PX4 commander: RC lost once manual_control_setpoint is older than COM_RC_LOSS_T; "lost" from
  // the start until a first frame (status.rc_signal_lost starts true).
  if (!in.rc_seen || older_than(in.now_us, in.rc_last_us, config_.rc_loss_timeout_us)) {
    causes |= failsafe_cause::kRcLoss;
  }
  // Data link: only after a first GCS heartbeat, then COM_DL_LOSS_T without one.
  if (in.gcs_seen && older_than(in.now_us, in.gcs_last_us, config_.dl_loss_timeout_us)) {
    causes |= failsafe_cause::kDataLinkLoss;
  }
  if (!in.state_seen || older_than(in.now_us, in.state_last_us, config_.state_loss_timeout_us)) {
    causes |= failsafe_cause::kStateLoss;
  }
  const std::uint8_t causes_before = causes_;
  if ((causes & failsafe_cause::kDataLinkLoss) != 0 &&
      (causes_before & failsafe_cause::kDataLinkLoss) == 0) {
    ++dl_loss_count_;
  }
  causes_ = causes;
  // PX4 commander: the navigator's termination request sets force_failsafe, which stays.
  if (in.flight_termination) terminated_ = true;
  const NavState before = nav_;
  const bool overridden_before = nav_ != nominal(decided_mode_);
  nav_ = decide(in);
  decided_mode_ = mode_;
  const bool overridden = nav_ != nominal(mode_);
  // Events are the failsafe's: a loss starts or ends, or its override of the mode changes. A
  // mode the pilot selects is not one.
  if (causes_ != causes_before || (nav_ != before && (overridden || overridden_before))) {
    event_ = FailsafeEvent{in.now_us, causes_before, causes_, before, nav_};
  } else if (event_) {
    event_.reset();
  }
  return nav_;
}

NavState Failsafe::link_loss_state(LinkLossAction a, NavState fallback, NavState recovery) {
  switch (a) {
    case LinkLossAction::Disabled:
      return fallback;
    case LinkLossAction::AutoRecover:  // PX4: needs global position and home, always valid here
      return recovery;
    case LinkLossAction::Hold:
      return NavState::Hold;
    case LinkLossAction::Terminate:
      terminated_ = true;
      return NavState::Termination;
    case LinkLossAction::Lockdown:
      return NavState::Lockdown;
    case LinkLossAction::Land:  // PX4: nav state AUTO_LAND, the main state is kept
      return NavState::Land;
    case LinkLossAction::Return:
      break;
  }
  // PX4 switches the main state to RTL as well: the return goes on after the link is back.
  mode_ = FlightMode::Return;
  return NavState::Return;
}

NavState Failsafe::decide(const FailsafeInput& in) {
  if (terminated_) return NavState::Termination;
  if (state_lost()) return NavState::NoState;
  const bool dl_action = config_.dl_loss_action != LinkLossAction::Disabled;
  const bool airborne = !in.landed;
  const auto rc_action = [this](NavState fallback) {
    return link_loss_state(config_.rc_loss_action, fallback, NavState::RcRecover);
  };
  const auto dl_action_state = [this](NavState fallback) {
    return link_loss_state(config_.dl_loss_action, fallback, NavState::DataLinkRecover);
  };
  switch (mode_) {
    case FlightMode::Stabilized:
      return rc_lost() ? rc_action(NavState::Stabilized) : NavState::Stabilized;
    case FlightMode::Mission:
      // RC loss alone never interrupts a mission; the data-link action does (armed, airborne).
      if (data_link_lost() && dl_action && airborne) return dl_action_state(NavState::Mission);
      if (!dl_action && rc_lost() && data_link_lost() && airborne && in.mission_finished) {
        return rc_action(NavState::Mission);
      }
      // PX4: with the navigator's stay_in_failsafe the nav state is left as it was (a recovery
      // past its comms hold goes on after the link is back).
      return in.stay_in_failsafe ? nav_ : NavState::Mission;
    case FlightMode::Hold:
      if (data_link_lost() && dl_action && airborne) return dl_action_state(NavState::Hold);
      if (rc_lost() && !dl_action) return rc_action(NavState::Hold);
      return NavState::Hold;
    case FlightMode::Return:
      return NavState::Return;  // RTL ignores link loss
    case FlightMode::Land:
      return NavState::Land;  // so does AUTO_LAND (set_nav_state has no link-loss case for it)
  }
  return NavState::Mission;
}

}  // namespace fc
