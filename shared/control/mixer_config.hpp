// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/core/actuator.hpp"

namespace fc {

/// Which actuator_controls group-0 input drives an output.
enum class MixerInput : std::uint8_t { Roll = 0, Pitch = 1, Yaw = 2, Throttle = 3 };

/// One PX4 simple-mixer output line (`S:` / `O:` semantics, unscaled from x10000):
///   out = in * (in < 0 ? neg_scale : pos_scale) + offset, then clamped to [min, max].
/// Reversal is negative scales; trim is the offset.
struct MixerOutput {
  MixerInput input = MixerInput::Roll;
  float neg_scale = 1.0F;
  float pos_scale = 1.0F;
  float offset = 0.0F;
  float min = -1.0F;
  float max = 1.0F;
};

/// The paper's airframe, indexed by fc::Actuator. The physical sign convention of actuator.hpp
/// makes the default mixer the identity: AIL_L = AIL_R = +roll, ELE = +pitch, RUD = +yaw,
/// THR = throttle in [0, 1].
struct MixerConfig {
  std::array<MixerOutput, kActuatorCount> outputs{{
      {MixerInput::Roll, 1.0F, 1.0F, 0.0F, -1.0F, 1.0F},     // AIL_L
      {MixerInput::Roll, 1.0F, 1.0F, 0.0F, -1.0F, 1.0F},     // AIL_R
      {MixerInput::Pitch, 1.0F, 1.0F, 0.0F, -1.0F, 1.0F},    // ELE
      {MixerInput::Throttle, 1.0F, 1.0F, 0.0F, 0.0F, 1.0F},  // THR
      {MixerInput::Yaw, 1.0F, 1.0F, 0.0F, -1.0F, 1.0F},      // RUD
  }};
};

/// Channels of the PWM stage: PX4's PWM_AUX_* parameter set (PWM_AUX_DIS1..8, PWM_AUX_TRIM1..8).
/// A board's own output count lives in its folder and is checked against this one.
inline constexpr std::size_t kAuxChannels = 8;

/// PWM_MOTOR_OFF, us (drv_pwm_output.h): a throttle channel without its own disarmed value.
inline constexpr std::uint16_t kPwmMotorOffUs = 900;

/// The PWM stage (PX4 pwm_limit semantics, per AUX channel):
///   s = (throttle channel ? 2 u - 1 : u)      (PX4's throttle mixer maps 0..1 to -1..1)
///   s = clamp(s + trim, -1, 1); s = reversed ? -s : s
///   pulse = (max + min)/2 + s (max - min)/2, rounded to the nearest us
/// Disarmed: each channel outputs its disarmed pulse. A non-finite command outputs the disarmed
/// pulse (counted). Unassigned channels always output their disarmed pulse.
struct PwmConfig {
  /// Actuator on AUX(n+1); kActuatorCount marks an unassigned channel. Default AUX1..5 =
  /// AIL_L, AIL_R, ELE, THR, RUD (the fc::Actuator order).
  std::array<std::uint8_t, kAuxChannels> actuator_on_aux{
      0, 1, 2, 3, 4, kActuatorCount, kActuatorCount, kActuatorCount};
  std::uint16_t min_us = 1000;  ///< PWM_AUX_MIN
  std::uint16_t max_us = 2000;  ///< PWM_AUX_MAX
  /// Disarmed pulse per channel, us: PWM_AUX_DISn, or (PWM_AUX_DISn = -1) PWM_AUX_DISARMED for a
  /// surface and PWM_MOTOR_OFF for the throttle channel.
  std::array<std::uint16_t, kAuxChannels> disarmed_us{1500, 1500, 1500, kPwmMotorOffUs,
                                                      1500, 1500, 1500, 1500};
  std::uint8_t reverse_mask = 0;           ///< PWM_AUX_REV: bit n reverses AUX(n+1)
  std::array<float, kAuxChannels> trim{};  ///< PWM_AUX_TRIMn, normalised [-0.2, 0.2]
};

}  // namespace fc
