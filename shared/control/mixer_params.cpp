// SPDX-License-Identifier: MIT
#include "shared/control/mixer_params.hpp"

namespace fc {

namespace {

struct OutputParamNames {
  std::string_view rev, trim, min, max, aux;
};

// Indexed by fc::Actuator.
constexpr std::array<OutputParamNames, kActuatorCount> kOutputNames{{
    {"MIX_AILL_REV", "MIX_AILL_TRIM", "MIX_AILL_MIN", "MIX_AILL_MAX", "MIX_AILL_AUX"},
    {"MIX_AILR_REV", "MIX_AILR_TRIM", "MIX_AILR_MIN", "MIX_AILR_MAX", "MIX_AILR_AUX"},
    {"MIX_ELE_REV", "MIX_ELE_TRIM", "MIX_ELE_MIN", "MIX_ELE_MAX", "MIX_ELE_AUX"},
    {"MIX_THR_REV", "MIX_THR_TRIM", "MIX_THR_MIN", "MIX_THR_MAX", "MIX_THR_AUX"},
    {"MIX_RUD_REV", "MIX_RUD_TRIM", "MIX_RUD_MIN", "MIX_RUD_MAX", "MIX_RUD_AUX"},
}};

constexpr std::array<std::string_view, kAuxChannels> kDisNames{
    "PWM_AUX_DIS1", "PWM_AUX_DIS2", "PWM_AUX_DIS3", "PWM_AUX_DIS4",
    "PWM_AUX_DIS5", "PWM_AUX_DIS6", "PWM_AUX_DIS7", "PWM_AUX_DIS8"};
constexpr std::array<std::string_view, kAuxChannels> kTrimNames{
    "PWM_AUX_TRIM1", "PWM_AUX_TRIM2", "PWM_AUX_TRIM3", "PWM_AUX_TRIM4",
    "PWM_AUX_TRIM5", "PWM_AUX_TRIM6", "PWM_AUX_TRIM7", "PWM_AUX_TRIM8"};

// The default mixer's input for each actuator (the identity of actuator.hpp's sign convention).
constexpr std::array<MixerInput, kActuatorCount> kInputOf{
    MixerInput::Roll, MixerInput::Roll, MixerInput::Pitch, MixerInput::Throttle, MixerInput::Yaw};

MixerParamsResult fail(MixerConfigError e, std::string_view name) {
  MixerParamsResult r;
  r.error = e;
  r.offending_name = name;
  return r;
}

}  // namespace

std::string_view to_string(MixerConfigError e) {
  switch (e) {
    case MixerConfigError::None:
      return "ok";
    case MixerConfigError::MissingParam:
      return "parameter missing from the store";
    case MixerConfigError::LimitOrder:
      return "output lower limit above its upper limit";
    case MixerConfigError::PwmRange:
      return "PWM_AUX_MIN must be below PWM_AUX_MAX";
    case MixerConfigError::AuxShared:
      return "two outputs assigned to the same AUX channel";
  }
  return "unknown error";
}

MixerParamsResult mixer_config(const ParamStore& store) {
  for (const ParamDef& d : kMixerParams) {
    if (!store.find(d.name)) return fail(MixerConfigError::MissingParam, d.name);
  }
  MixerParamsResult r;
  r.pwm.actuator_on_aux.fill(static_cast<std::uint8_t>(kActuatorCount));
  for (std::size_t k = 0; k < kActuatorCount; ++k) {
    const OutputParamNames& n = kOutputNames[k];
    const bool reversed = store.get_int(n.rev) != 0;
    const float trim = store.get(n.trim);
    MixerOutput o;
    o.input = kInputOf[k];
    o.neg_scale = reversed ? -1.0F : 1.0F;
    o.pos_scale = o.neg_scale;
    // Reversed throttle runs 1 -> 0, so it keeps the [0, 1] range.
    o.offset = (reversed && k == index_of(Actuator::Thr)) ? 1.0F + trim : trim;
    o.min = store.get(n.min);
    o.max = store.get(n.max);
    if (o.min > o.max) return fail(MixerConfigError::LimitOrder, n.min);
    r.mixer.outputs[k] = o;

    const auto aux = static_cast<std::size_t>(store.get_int(n.aux) - 1);  // bounds 1..8
    if (aux >= kAuxChannels) return fail(MixerConfigError::AuxShared, n.aux);
    if (r.pwm.actuator_on_aux[aux] != kActuatorCount)
      return fail(MixerConfigError::AuxShared, n.aux);
    r.pwm.actuator_on_aux[aux] = static_cast<std::uint8_t>(k);
  }
  const std::int32_t min_us = store.get_int("PWM_AUX_MIN");
  const std::int32_t max_us = store.get_int("PWM_AUX_MAX");
  if (min_us >= max_us) return fail(MixerConfigError::PwmRange, "PWM_AUX_MIN");
  r.pwm.min_us = static_cast<std::uint16_t>(min_us);
  r.pwm.max_us = static_cast<std::uint16_t>(max_us);
  r.pwm.reverse_mask = static_cast<std::uint8_t>(store.get_int("PWM_AUX_REV"));
  const std::int32_t disarmed_us = store.get_int("PWM_AUX_DISARMED");
  for (std::size_t ch = 0; ch < kAuxChannels; ++ch) {
    const std::int32_t dis = store.get_int(kDisNames[ch]);
    const bool throttle = r.pwm.actuator_on_aux[ch] == index_of(Actuator::Thr);
    // A motor must never see the servo centre pulse when disarmed.
    const std::int32_t fallback = throttle ? kPwmMotorOffUs : disarmed_us;
    r.pwm.disarmed_us[ch] = static_cast<std::uint16_t>(dis < 0 ? fallback : dis);
    r.pwm.trim[ch] = store.get(kTrimNames[ch]);
  }
  return r;
}

}  // namespace fc
