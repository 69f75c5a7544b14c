// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

/// Catapult / hand-launch detection settings, SI units (PX4 v1.10 defaults).
struct LaunchConfig {
  bool enabled = false;                           ///< LAUN_ALL_ON (v1.10 default off: fly at once)
  float accel_threshold_m_s2 = 30.0F;             ///< LAUN_CAT_A
  float time_threshold_s = 0.05F;                 ///< LAUN_CAT_T
  float motor_delay_s = 0.0F;                     ///< LAUN_CAT_MDEL
  float pitch_max_prethrottle_rad = 0.52359878F;  ///< LAUN_CAT_PMAX (30 deg)
};

/// Where the launch is. Ordered: each state follows the previous one.
enum class LaunchState : std::uint8_t {
  Waiting,         ///< on the rail / in the hand: wings level, idle throttle, integrators reset
  ControlEnabled,  ///< launched, attitude controlled, motor still at idle (LAUN_CAT_MDEL)
  MotorsEnabled,   ///< launched, full take-off throttle
};

/// PX4 v1.10 catapult launch detection: forward specific force above LAUN_CAT_A for longer than
/// LAUN_CAT_T (continuously) means launched; then LAUN_CAT_MDEL s later the motor may run.
class LaunchDetector {
 public:
  explicit LaunchDetector(const LaunchConfig& config = {});
  void configure(const LaunchConfig& config);
  void reset();

  /// accel_x: body x specific force, m/s^2 (FRD accelerometer). dt s.
  /// With detection disabled the state is MotorsEnabled at once.
  LaunchState update(float dt_s, float accel_x_m_s2);

  LaunchState state() const { return state_; }
  bool launched() const { return state_ != LaunchState::Waiting; }
  /// Pitch ceiling while the motor is not yet at full throttle (LAUN_CAT_PMAX), else `default_rad`.
  float pitch_max(float default_rad) const;

 private:
  LaunchConfig config_;
  LaunchState state_ = LaunchState::Waiting;
  float accel_time_s_ = 0.0F;   ///< how long the threshold has been exceeded
  float motor_delay_s_ = 0.0F;  ///< time since detection
};

}  // namespace fc
