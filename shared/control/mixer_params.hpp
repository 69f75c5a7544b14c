// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/control/mixer_config.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// Mixer and AUX PWM parameters. PX4 v1.10 keeps the mixer in a file (.mix); here the per-output
/// lines are parameters (MIX_*), and the PWM stage keeps PX4's PWM_AUX_* names and defaults
/// (pwm_params_aux.c): PWM_AUX_MIN 1000, PWM_AUX_MAX 2000, PWM_AUX_DISARMED 1500, PWM_AUX_DISn -1
/// (= use the global value; a throttle channel then uses PWM_MOTOR_OFF 900), PWM_AUX_TRIMn 0,
/// PWM_AUX_REV bitmask (bit n-1 = AUXn), PWM_AUX_RATE 50 Hz (rc.fw_defaults; used by the firmware).
///   MIX_<out>_REV   1 reverses the output (negative scales)
///   MIX_<out>_TRIM  offset added after scaling, normalised
///   MIX_<out>_MIN/MAX  output limits, normalised (THR in [0, 1])
///   MIX_<out>_AUX   AUX channel 1..8 carrying the output; every output needs its own channel
/// <out> is AILL, AILR, ELE, THR, RUD. Defaults: identity mixer on AUX1..5 in fc::Actuator order.
inline constexpr std::array<ParamDef, 46> kMixerParams{{
    {"MIX_AILL_REV", ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "Reverse left aileron output"},
    {"MIX_AILL_TRIM", ParamType::Float, 0.0F, -0.5F, 0.5F, "", "Left aileron trim"},
    {"MIX_AILL_MIN", ParamType::Float, -1.0F, -1.0F, 1.0F, "", "Left aileron lower limit"},
    {"MIX_AILL_MAX", ParamType::Float, 1.0F, -1.0F, 1.0F, "", "Left aileron upper limit"},
    {"MIX_AILL_AUX", ParamType::Int32, 1.0F, 1.0F, 8.0F, "", "AUX channel of left aileron"},
    {"MIX_AILR_REV", ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "Reverse right aileron output"},
    {"MIX_AILR_TRIM", ParamType::Float, 0.0F, -0.5F, 0.5F, "", "Right aileron trim"},
    {"MIX_AILR_MIN", ParamType::Float, -1.0F, -1.0F, 1.0F, "", "Right aileron lower limit"},
    {"MIX_AILR_MAX", ParamType::Float, 1.0F, -1.0F, 1.0F, "", "Right aileron upper limit"},
    {"MIX_AILR_AUX", ParamType::Int32, 2.0F, 1.0F, 8.0F, "", "AUX channel of right aileron"},
    {"MIX_ELE_REV", ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "Reverse elevator output"},
    {"MIX_ELE_TRIM", ParamType::Float, 0.0F, -0.5F, 0.5F, "", "Elevator trim"},
    {"MIX_ELE_MIN", ParamType::Float, -1.0F, -1.0F, 1.0F, "", "Elevator lower limit"},
    {"MIX_ELE_MAX", ParamType::Float, 1.0F, -1.0F, 1.0F, "", "Elevator upper limit"},
    {"MIX_ELE_AUX", ParamType::Int32, 3.0F, 1.0F, 8.0F, "", "AUX channel of elevator"},
    {"MIX_THR_REV", ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "Reverse throttle output (1 - u)"},
    {"MIX_THR_TRIM", ParamType::Float, 0.0F, -0.5F, 0.5F, "", "Throttle offset"},
    {"MIX_THR_MIN", ParamType::Float, 0.0F, 0.0F, 1.0F, "", "Throttle lower limit"},
    {"MIX_THR_MAX", ParamType::Float, 1.0F, 0.0F, 1.0F, "", "Throttle upper limit"},
    {"MIX_THR_AUX", ParamType::Int32, 4.0F, 1.0F, 8.0F, "", "AUX channel of throttle"},
    {"MIX_RUD_REV", ParamType::Int32, 0.0F, 0.0F, 1.0F, "", "Reverse rudder output"},
    {"MIX_RUD_TRIM", ParamType::Float, 0.0F, -0.5F, 0.5F, "", "Rudder trim"},
    {"MIX_RUD_MIN", ParamType::Float, -1.0F, -1.0F, 1.0F, "", "Rudder lower limit"},
    {"MIX_RUD_MAX", ParamType::Float, 1.0F, -1.0F, 1.0F, "", "Rudder upper limit"},
    {"MIX_RUD_AUX", ParamType::Int32, 5.0F, 1.0F, 8.0F, "", "AUX channel of rudder"},
    {"PWM_AUX_MIN", ParamType::Int32, 1000.0F, 800.0F, 1400.0F, "us", "AUX PWM minimum"},
    {"PWM_AUX_MAX", ParamType::Int32, 2000.0F, 1600.0F, 2200.0F, "us", "AUX PWM maximum"},
    {"PWM_AUX_DISARMED", ParamType::Int32, 1500.0F, 0.0F, 2200.0F, "us", "AUX PWM when disarmed"},
    {"PWM_AUX_REV", ParamType::Int32, 0.0F, 0.0F, 255.0F, "", "AUX reversal bitmask"},
    {"PWM_AUX_RATE", ParamType::Int32, 50.0F, 0.0F, 400.0F, "Hz", "AUX PWM rate"},
    {"PWM_AUX_DIS1", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX1 disarmed (-1: default)"},
    {"PWM_AUX_DIS2", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX2 disarmed (-1: default)"},
    {"PWM_AUX_DIS3", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX3 disarmed (-1: default)"},
    {"PWM_AUX_DIS4", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX4 disarmed (-1: default)"},
    {"PWM_AUX_DIS5", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX5 disarmed (-1: default)"},
    {"PWM_AUX_DIS6", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX6 disarmed (-1: default)"},
    {"PWM_AUX_DIS7", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX7 disarmed (-1: default)"},
    {"PWM_AUX_DIS8", ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", "AUX8 disarmed (-1: default)"},
    {"PWM_AUX_TRIM1", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX1 trim (normalised)"},
    {"PWM_AUX_TRIM2", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX2 trim (normalised)"},
    {"PWM_AUX_TRIM3", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX3 trim (normalised)"},
    {"PWM_AUX_TRIM4", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX4 trim (normalised)"},
    {"PWM_AUX_TRIM5", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX5 trim (normalised)"},
    {"PWM_AUX_TRIM6", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX6 trim (normalised)"},
    {"PWM_AUX_TRIM7", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX7 trim (normalised)"},
    {"PWM_AUX_TRIM8", ParamType::Float, 0.0F, -0.2F, 0.2F, "", "AUX8 trim (normalised)"},
}};
static_assert(param_table_valid(kMixerParams));

enum class MixerConfigError : std::uint8_t {
  None,
  MissingParam,  ///< the store lacks a name of kMixerParams
  LimitOrder,    ///< an output's MIN > MAX
  PwmRange,      ///< PWM_AUX_MIN >= PWM_AUX_MAX
  AuxShared,     ///< two outputs on the same AUX channel
};

std::string_view to_string(MixerConfigError e);

struct MixerParamsResult {
  MixerConfig mixer{};
  PwmConfig pwm{};
  MixerConfigError error = MixerConfigError::None;
  std::string_view offending_name{};  ///< the parameter at fault
};

/// Reads kMixerParams from a store. Validate-then-use: on error both configs hold the defaults.
MixerParamsResult mixer_config(const ParamStore& store);

}  // namespace fc
