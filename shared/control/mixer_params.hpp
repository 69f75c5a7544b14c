// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <utility>

#include "shared/control/mixer_config.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_rows.hpp"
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
/// Layout: the MIX_ rows per output (fc::Actuator order, MixerParamField order), the five global
/// PWM_AUX_ rows, then PWM_AUX_DIS1..8 and PWM_AUX_TRIM1..8; the per-output and per-channel rows
/// are generated.
enum class MixerParamField : std::size_t { Rev, Trim, Min, Max, Aux };
inline constexpr std::size_t kMixerParamFieldCount = 5;
/// The global PWM_AUX_ rows, written out (they come after the per-output rows).
inline constexpr std::array<ParamDef, 5> kPwmAuxGlobalParams{{
    {"PWM_AUX_MIN", ParamType::Int32, 1000.0F, 800.0F, 1400.0F, "us", "AUX PWM minimum"},
    {"PWM_AUX_MAX", ParamType::Int32, 2000.0F, 1600.0F, 2200.0F, "us", "AUX PWM maximum"},
    {"PWM_AUX_DISARMED", ParamType::Int32, 1500.0F, 0.0F, 2200.0F, "us", "AUX PWM when disarmed"},
    {"PWM_AUX_REV", ParamType::Int32, 0.0F, 0.0F, 255.0F, "", "AUX reversal bitmask"},
    {"PWM_AUX_RATE", ParamType::Int32, 50.0F, 0.0F, 400.0F, "Hz", "AUX PWM rate"},
}};

/// Index in kMixerParams of output `actuator`'s (fc::Actuator index) field `f`.
constexpr std::size_t mixer_param_index(std::size_t actuator, MixerParamField f) {
  return actuator * kMixerParamFieldCount + static_cast<std::size_t>(f);
}
/// Index in kMixerParams of PWM_AUX_DIS<ch + 1> and of PWM_AUX_TRIM<ch + 1>.
constexpr std::size_t pwm_aux_disarmed_index(std::size_t ch) {
  return kActuatorCount * kMixerParamFieldCount + kPwmAuxGlobalParams.size() + ch;
}
constexpr std::size_t pwm_aux_trim_index(std::size_t ch) {
  return pwm_aux_disarmed_index(kAuxChannels) + ch;
}

namespace detail {
/// One mixer output's rows: its name code, its description label, and how throttle differs
/// (its range is [0, 1], its reversal is 1 - u, its trim an offset).
struct MixerOutputRow {
  std::string_view code;
  std::string_view label;
  std::string_view reverse_note;
  std::string_view trim_word;
  float min = -1.0F;
  float max = 1.0F;
};
/// Indexed by fc::Actuator.
inline constexpr std::array<MixerOutputRow, kActuatorCount> kMixerOutputRows{{
    {"AILL", "left aileron", "", "trim", -1.0F, 1.0F},
    {"AILR", "right aileron", "", "trim", -1.0F, 1.0F},
    {"ELE", "elevator", "", "trim", -1.0F, 1.0F},
    {"THR", "throttle", " (1 - u)", "offset", 0.0F, 1.0F},
    {"RUD", "rudder", "", "trim", -1.0F, 1.0F},
}};
inline constexpr std::array<std::string_view, kMixerParamFieldCount> kMixerParamSuffix{
    "_REV", "_TRIM", "_MIN", "_MAX", "_AUX"};

constexpr std::size_t mixer_param_count() {
  return pwm_aux_trim_index(kAuxChannels);
}

/// The generated rows' names and descriptions, by kMixerParams index (the global rows: empty).
constexpr std::array<ParamRowText, mixer_param_count()> mixer_row_texts() {
  std::array<ParamRowText, mixer_param_count()> t{};
  for (std::size_t k = 0; k < kActuatorCount; ++k) {
    const MixerOutputRow& o = kMixerOutputRows[k];
    for (std::size_t f = 0; f < kMixerParamFieldCount; ++f) {
      const auto field = static_cast<MixerParamField>(f);
      ParamRowText& r = t[mixer_param_index(k, field)];
      r.name = {"MIX_", o.code, kMixerParamSuffix[f]};
      switch (field) {
        case MixerParamField::Rev:
          r.description = {"Reverse ", o.label, " output", o.reverse_note};
          break;
        case MixerParamField::Trim:
          r.description = {o.label, " ", o.trim_word};
          break;
        case MixerParamField::Min:
          r.description = {o.label, " lower limit"};
          break;
        case MixerParamField::Max:
          r.description = {o.label, " upper limit"};
          break;
        case MixerParamField::Aux:
          r.description = {"AUX channel of ", o.label};
          break;
      }
      r.description.capitalise();
    }
  }
  for (std::size_t ch = 0; ch < kAuxChannels; ++ch) {
    ParamRowText& dis = t[pwm_aux_disarmed_index(ch)];
    dis.name = {"PWM_AUX_DIS"};
    dis.name.append_digit(ch + 1);
    dis.description = {"AUX"};
    dis.description.append_digit(ch + 1);
    dis.description.append(" disarmed (-1: default)");
    ParamRowText& trim = t[pwm_aux_trim_index(ch)];
    trim.name = {"PWM_AUX_TRIM"};
    trim.name.append_digit(ch + 1);
    trim.description = {"AUX"};
    trim.description.append_digit(ch + 1);
    trim.description.append(" trim (normalised)");
  }
  return t;
}
/// Built at compile time only: the table's strings point into the packed copy.
inline constexpr auto kMixerTextsUnpacked = mixer_row_texts();
inline constexpr auto kMixerTexts =
    pack_param_texts<packed_size(kMixerTextsUnpacked)>(kMixerTextsUnpacked);

constexpr std::array<ParamDef, mixer_param_count()> mixer_params() {
  std::array<ParamDef, mixer_param_count()> p{};
  const auto text = [](std::size_t i) {
    return std::pair{kMixerTexts.name(i), kMixerTexts.description(i)};
  };
  for (std::size_t k = 0; k < kActuatorCount; ++k) {
    const MixerOutputRow& o = kMixerOutputRows[k];
    const auto row = [&](MixerParamField f, ParamType type, float def, float min, float max) {
      const std::size_t i = mixer_param_index(k, f);
      p[i] = {text(i).first, type, def, min, max, "", text(i).second};
    };
    row(MixerParamField::Rev, ParamType::Int32, 0.0F, 0.0F, 1.0F);
    row(MixerParamField::Trim, ParamType::Float, 0.0F, -0.5F, 0.5F);
    row(MixerParamField::Min, ParamType::Float, o.min, o.min, o.max);
    row(MixerParamField::Max, ParamType::Float, o.max, o.min, o.max);
    row(MixerParamField::Aux, ParamType::Int32, static_cast<float>(k + 1), 1.0F,
        static_cast<float>(kAuxChannels));
  }
  for (std::size_t g = 0; g < kPwmAuxGlobalParams.size(); ++g)
    p[kActuatorCount * kMixerParamFieldCount + g] = kPwmAuxGlobalParams[g];
  for (std::size_t ch = 0; ch < kAuxChannels; ++ch) {
    const std::size_t d = pwm_aux_disarmed_index(ch);
    p[d] = {text(d).first, ParamType::Int32, -1.0F, -1.0F, 2200.0F, "us", text(d).second};
    const std::size_t t = pwm_aux_trim_index(ch);
    p[t] = {text(t).first, ParamType::Float, 0.0F, -0.2F, 0.2F, "", text(t).second};
  }
  return p;
}

}  // namespace detail

inline constexpr std::array<ParamDef, detail::mixer_param_count()> kMixerParams =
    detail::mixer_params();
static_assert(param_texts_fit(detail::kMixerTextsUnpacked),
              "a mixer parameter name or description is too long");
static_assert(param_table_valid(kMixerParams));
/// The table the generator replaced, field for field (names, order, defaults, bounds, units,
/// descriptions): parameter files and logs keep their names and indices. A change meant to be
/// made updates the constant (GCC's note "the comparison reduces to" gives the new value).
static_assert(kMixerParams.size() == 46 &&
                  param_table_fingerprint(kMixerParams) == 0x8d092a835fd9c390ULL,
              "kMixerParams changed: parameter files and logs would change");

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
