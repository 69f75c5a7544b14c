// SPDX-License-Identifier: MIT
#pragma once
// The navigator half of NAV_RCL_ACT / NAV_DLL_ACT = 4, PX4 v1.10's auto-recovery after the CASA
// Outback Challenge rules (navigator RCLoss and DataLinkLoss): a fixed sequence of timed loiters
// that ends in flight termination unless the link comes back first. Pure: the caller gives the
// aircraft's position and the time step; float, no heap, no clock reads.
#include <Eigen/Core>
#include <cstdint>
#include <string_view>

namespace fc {

/// Where the recovery is (PX4's RCL_STATE_* and DLL_STATE_*).
enum class RecoveryStage : std::uint8_t {
  None = 0,          ///< not in a recovery
  RcLoiter = 1,      ///< RC loss: loiter where the loss happened for NAV_RCL_LT
  CommsHold = 2,     ///< data-link loss: fly to the comms-hold point, loiter NAV_DLL_CH_T
  AirfieldHome = 3,  ///< data-link loss: fly to the airfield home point, loiter NAV_DLL_AH_T
  Terminate = 4,     ///< time is up: flight termination requested (latched by the commander)
};

constexpr std::string_view to_string(RecoveryStage s) {
  switch (s) {
    case RecoveryStage::None:
      return "none";
    case RecoveryStage::RcLoiter:
      return "rc-loiter";
    case RecoveryStage::CommsHold:
      return "comms-hold";
    case RecoveryStage::AirfieldHome:
      return "airfield-home";
    case RecoveryStage::Terminate:
      return "terminate";
  }
  return "?";
}

/// One loiter point of the recovery, in the home frame.
struct RecoveryPoint {
  Eigen::Vector2f ne = Eigen::Vector2f::Zero();  ///< north/east from home, m
  float alt_m = 0.0F;                            ///< above home, m
};

/// The recovery's settings (kFailsafeParams: NAV_RCL_LT, NAV_DLL_*, NAV_AH_*), SI units, the
/// points already projected into the home frame.
struct AutoRecoveryConfig {
  float rc_loiter_time_s = 120.0F;      ///< NAV_RCL_LT; <= 0: terminate at once
  RecoveryPoint comms_hold{};           ///< NAV_DLL_CH_LAT / LON / ALT
  float comms_hold_time_s = 120.0F;     ///< NAV_DLL_CH_T
  RecoveryPoint airfield_home{};        ///< NAV_AH_LAT / LON / ALT
  float airfield_home_time_s = 120.0F;  ///< NAV_DLL_AH_T
  std::uint16_t max_dl_losses = 2;      ///< NAV_DLL_N: after more losses, straight to airfield home
  bool skip_comms_hold = false;         ///< NAV_DLL_CHSK
};

/// PX4 v1.10 RCLoss / DataLinkLoss: each stage is a loiter with a time limit
/// (NAV_CMD_LOITER_TIME_LIMIT): its clock runs once the circle is reached (3-D distance within the
/// acceptance radius, height within the altitude acceptance), and when it runs out the next stage
/// starts. Each activation starts again from the beginning, as PX4's on_activation() does.
class AutoRecovery {
 public:
  explicit AutoRecovery(const AutoRecoveryConfig& config = {}) : config_(config) {}

  /// RC loss: loiter at the aircraft's position and height, or terminate at once if NAV_RCL_LT
  /// is not positive.
  RecoveryStage start_rc(const Eigen::Vector2f& pos_ne, float alt_m);
  /// Data-link loss number `dl_losses` (1 for the first since boot): the comms-hold point, or the
  /// airfield home if that count is above NAV_DLL_N or NAV_DLL_CHSK skips the comms hold.
  RecoveryStage start_dl(std::uint32_t dl_losses);
  /// Ends the recovery (the link came back, or another mode flies).
  void stop() { stage_ = RecoveryStage::None; }

  /// One navigator step of dt_s seconds with the aircraft at pos_ne / alt_m. acceptance_m: the
  /// horizontal acceptance of a loiter (PX4: max(1.2 R, L1 switch distance)); alt_acceptance_m:
  /// NAV_FW_ALT_RAD. Returns the stage, advanced when the current loiter's time ran out.
  RecoveryStage update(float dt_s, const Eigen::Vector2f& pos_ne, float alt_m, float acceptance_m,
                       float alt_acceptance_m);

  RecoveryStage stage() const { return stage_; }
  bool active() const { return stage_ != RecoveryStage::None; }
  /// The point the current stage loiters about (meaningless for None and Terminate).
  const RecoveryPoint& target() const { return target_; }
  bool reached() const { return reached_; }           ///< the loiter circle was reached
  float time_left_s() const { return time_left_s_; }  ///< of the current loiter
  /// PX4's mission_result.stay_in_failsafe: set once the recovery is past the comms hold (or
  /// terminates); in Mission the nav state then stays in the recovery when the link returns.
  bool stay_in_failsafe() const { return stay_in_failsafe_; }
  /// PX4's mission_result.flight_termination: the recovery asks the commander to terminate.
  bool termination_requested() const { return stage_ == RecoveryStage::Terminate; }
  const AutoRecoveryConfig& config() const { return config_; }

 private:
  void enter(RecoveryStage s, const RecoveryPoint& at, float time_s);

  AutoRecoveryConfig config_;
  RecoveryStage stage_ = RecoveryStage::None;
  RecoveryPoint target_{};
  float time_left_s_ = 0.0F;
  bool reached_ = false;
  bool stay_in_failsafe_ = false;
};

}  // namespace fc
