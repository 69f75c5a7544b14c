// SPDX-License-Identifier: MIT
// The only float code of the failure model: parameters (float) to the integer configuration.
#include "shared/failure/failure_config.hpp"

#include "shared/failure/failure_params.hpp"
#include "shared/failure/failure_table.hpp"

namespace fc {
namespace {

constexpr std::array<std::string_view, kActuatorCount> kModeParams{
    "FW_AF_MODE_AIL_L", "FW_AF_MODE_AIL_R", "FW_AF_MODE_ELE", "FW_AF_MODE_THR", "FW_AF_MODE_RUD"};
constexpr std::array<std::string_view, kActuatorCount> kValueParams{
    "FW_AF_VAL_AIL_L", "FW_AF_VAL_AIL_R", "FW_AF_VAL_ELE", "FW_AF_VAL_THR", "FW_AF_VAL_RUD"};

/// round(x) for x >= 0 as an integer, without libm's rounding-mode dependence: floor(x + 0.5).
std::uint32_t round_nonneg(float x) {
  return static_cast<std::uint32_t>(x + 0.5F);
}

}  // namespace

std::string_view to_string(FailureConfigError e) {
  switch (e) {
    case FailureConfigError::None:
      return "ok";
    case FailureConfigError::MissingParam:
      return "parameter missing from the store";
    case FailureConfigError::ProbabilitiesAbove1:
      return "FW_AF_LB_PROB + FW_AF_GS_PROB exceeds 1";
  }
  return "unknown error";
}

FailureConfigResult load_failure_config(const ParamStore& params) {
  FailureConfigResult r{};
  for (const ParamDef& d : kFailureParams) {
    if (!params.find(d.name)) {
      r.error = FailureConfigError::MissingParam;
      r.param = d.name;
      return r;
    }
  }
  FailureConfig& c = r.config;
  c.enabled = params.get_int("FW_AF_EN") != 0;
  // The store keeps values inside the table's bounds, so every conversion below is in range.
  c.p_loop_ppm = round_nonneg(params.get("FW_AF_LB_PROB") * 1.0e6F);
  c.p_ground_ppm = round_nonneg(params.get("FW_AF_GS_PROB") * 1.0e6F);
  if (c.p_loop_ppm + c.p_ground_ppm > kPpmOne) {
    r.error = FailureConfigError::ProbabilitiesAbove1;
    r.param = "FW_AF_GS_PROB";
    return r;
  }
  c.max_order = static_cast<std::uint8_t>(params.get_int("FW_AF_MAX_ORDER"));
  c.seed = static_cast<std::uint32_t>(params.get_int("FW_AF_SEED"));
  c.step_period_us = round_nonneg(1.0e6F / params.get("FW_AF_TRANS_FREQ"));
  c.rc_channel = static_cast<std::uint8_t>(params.get_int("FW_AF_RC_CHAN"));
  c.rc_threshold_us = static_cast<std::uint16_t>(params.get_int("FW_AF_RC_THRESH"));
  for (std::size_t i = 0; i < kActuatorCount; ++i) {
    c.effect[i] = static_cast<FailureEffect>(params.get_int(kModeParams[i]));
    c.value[i] = params.get(kValueParams[i]);
  }
  c.stuck_frac_q16 = round_nonneg(params.get("FW_AF_STUCK_FRAC") * 65536.0F);
  c.loe_k = params.get("FW_AF_LOE_K");
  c.table = static_cast<FailureTableKind>(params.get_int("FW_AF_TABLE"));
  c.inject = static_cast<FailureInjectionPoint>(params.get_int("FW_AF_INJECT"));
  return r;
}

SensorFailureConfigResult load_sensor_failure_config(const ParamStore& params,
                                                     const FailureConfig& base) {
  SensorFailureConfigResult r{};
  for (const ParamDef& d : kSensorFailureParams) {
    if (!params.find(d.name)) {
      r.error = FailureConfigError::MissingParam;
      r.param = d.name;
      return r;
    }
  }
  SensorFailureConfig& c = r.config;
  c.joint = params.get_int("FW_AF_SNS_EN") != 0;
  c.rules.max_order = static_cast<std::uint8_t>(params.get_int("FW_AF_SNS_ORDER"));
  c.rules.max_actuators = base.max_order;
  c.rules.p_loop_ppm = base.p_loop_ppm;
  c.rules.p_ground_ppm = base.p_ground_ppm;
  c.rules.sensor_weight_ppm = round_nonneg(params.get("FW_AF_SNS_W") * 1.0e6F);
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    const SensorEffectChoice& choice = kSensorEffectChoices[i];
    const ParamText name = param_text({"FW_AF_MODE_", kSensorNames[i]});
    const std::size_t mode =
        choice.count > 1U ? static_cast<std::size_t>(params.get_int(name.view())) : 0U;
    c.injector.effect[i] = choice.effect[mode < choice.count ? mode : 0U];
    c.injector.magnitude[i] = params.get(failure_params_detail::kSensorRows[i].magnitude_name);
  }
  return r;
}

}  // namespace fc
