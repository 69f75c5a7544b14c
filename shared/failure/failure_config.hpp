// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_effect.hpp"
#include "shared/failure/joint_failure_table.hpp"
#include "shared/failure/sensor_failure_injector.hpp"
#include "shared/params/param_store.hpp"

namespace fc {

/// The failure system's settings, decided in integers (kFailureParams gives names and bounds).
struct FailureConfig {
  bool enabled = true;                       ///< FW_AF_EN: 0 = always pass-through
  std::uint32_t p_loop_ppm = 300'000;        ///< FW_AF_LB_PROB, stay probability, ppm
  std::uint32_t p_ground_ppm = 400'000;      ///< FW_AF_GS_PROB, back-to-ground probability, ppm
  std::uint8_t max_order = 3;                ///< FW_AF_MAX_ORDER, most actuators failed at once
  std::uint32_t seed = 1;                    ///< FW_AF_SEED
  std::uint32_t step_period_us = 1'000'000;  ///< 1 / FW_AF_TRANS_FREQ, us
  std::uint8_t rc_channel = 8;               ///< FW_AF_RC_CHAN, 1-based RC channel of the switch
  std::uint16_t rc_threshold_us = 1500;      ///< FW_AF_RC_THRESH: on when pulse > this, us
  std::array<FailureEffect, kActuatorCount> effect{};  ///< FW_AF_MODE_<ACT>
  std::array<float, kActuatorCount> value{};           ///< FW_AF_VAL_<ACT>, normalised command
  std::uint32_t stuck_frac_q16 = 1U << 16U;            ///< FW_AF_STUCK_FRAC, round(frac * 2^16)
  float loe_k = 0.0F;                                  ///< FW_AF_LOE_K, remaining effectiveness
  FailureTableKind table = FailureTableKind::Rules;    ///< FW_AF_TABLE
  FailureInjectionPoint inject = FailureInjectionPoint::Actuator;  ///< FW_AF_INJECT
};

enum class FailureConfigError : std::uint8_t { None, MissingParam, ProbabilitiesAbove1 };
std::string_view to_string(FailureConfigError e);

struct FailureConfigResult {
  FailureConfig config{};
  FailureConfigError error = FailureConfigError::None;
  std::string_view param;  ///< the parameter concerned, if any
  constexpr bool ok() const { return error == FailureConfigError::None; }
};

/// Reads kFailureParams from a store (values already range-checked by the store) and converts
/// them to integers deterministically: probabilities p -> round(p * 1e6) ppm (one IEEE single
/// multiply by the exact 1e6f, round half away from zero), period = round(1e6 / freq) us.
FailureConfigResult load_failure_config(const ParamStore& params);

/// The joint chain and the sensor injector, decided in integers (kSensorFailureParams).
struct SensorFailureConfig {
  bool joint = false;  ///< FW_AF_SNS_EN: the joint chain instead of the actuator-only one
  /// FW_AF_SNS_ORDER, FW_AF_SNS_W (ppm of an actuator's weight), and the actuator chain's
  /// FW_AF_MAX_ORDER, FW_AF_LB_PROB, FW_AF_GS_PROB
  JointRules rules{};
  SensorInjectorConfig injector{};  ///< FW_AF_MODE_<SNS> and the magnitudes
};

struct SensorFailureConfigResult {
  SensorFailureConfig config{};
  FailureConfigError error = FailureConfigError::None;
  std::string_view param;
  constexpr bool ok() const { return error == FailureConfigError::None; }
};

/// Reads kSensorFailureParams from a store holding them (alone or joined with kFailureParams); the
/// joint rules take p_loop, p_ground and the most actuators from `base` (load_failure_config of
/// the same parameters). The same integer conversions: weight ppm = round(FW_AF_SNS_W * 1e6).
SensorFailureConfigResult load_sensor_failure_config(const ParamStore& params,
                                                     const FailureConfig& base);

}  // namespace fc
