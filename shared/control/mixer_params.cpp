// SPDX-License-Identifier: MIT
#include "shared/control/mixer_params.hpp"

namespace fc {

namespace {

/// The name of output `k`'s field `f`, of PWM_AUX_DIS<ch + 1>, of PWM_AUX_TRIM<ch + 1>.
constexpr std::string_view output_name(std::size_t k, MixerParamField f) {
  return kMixerParams[mixer_param_index(k, f)].name;
}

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
    const bool reversed = store.get_int(output_name(k, MixerParamField::Rev)) != 0;
    const float trim = store.get(output_name(k, MixerParamField::Trim));
    MixerOutput o;
    o.input = kInputOf[k];
    o.neg_scale = reversed ? -1.0F : 1.0F;
    o.pos_scale = o.neg_scale;
    // Reversed throttle runs 1 -> 0, so it keeps the [0, 1] range.
    o.offset = (reversed && k == index_of(Actuator::Thr)) ? 1.0F + trim : trim;
    o.min = store.get(output_name(k, MixerParamField::Min));
    o.max = store.get(output_name(k, MixerParamField::Max));
    if (o.min > o.max)
      return fail(MixerConfigError::LimitOrder, output_name(k, MixerParamField::Min));
    r.mixer.outputs[k] = o;

    const std::string_view aux_name = output_name(k, MixerParamField::Aux);
    const auto aux = static_cast<std::size_t>(store.get_int(aux_name) - 1);  // bounds 1..8
    if (aux >= kAuxChannels) return fail(MixerConfigError::AuxShared, aux_name);
    if (r.pwm.actuator_on_aux[aux] != kActuatorCount)
      return fail(MixerConfigError::AuxShared, aux_name);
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
    const std::int32_t dis = store.get_int(kMixerParams[pwm_aux_disarmed_index(ch)].name);
    const bool throttle = r.pwm.actuator_on_aux[ch] == index_of(Actuator::Thr);
    // A motor must never see the servo centre pulse when disarmed.
    const std::int32_t fallback = throttle ? kPwmMotorOffUs : disarmed_us;
    r.pwm.disarmed_us[ch] = static_cast<std::uint16_t>(dis < 0 ? fallback : dis);
    r.pwm.trim[ch] = store.get(kMixerParams[pwm_aux_trim_index(ch)].name);
  }
  return r;
}

}  // namespace fc
