// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <initializer_list>
#include <string_view>

#include "shared/core/actuator.hpp"
#include "shared/failure/failure_component.hpp"
#include "shared/failure/failure_effect.hpp"
#include "shared/failure/sensor_failure_effect.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_rows.hpp"

namespace fc {

/// Largest FW_AF_MODE_<ACT> value: follows the effect enum.
inline constexpr float kFailureModeMax = static_cast<float>(kFailureEffectCount - 1U);
inline constexpr float kFailureInjectMax = static_cast<float>(kFailureInjectionPointCount - 1U);
inline constexpr float kFailureTableMax = static_cast<float>(kFailureTableKindCount - 1U);

/// Text of a generated failure parameter row (names and descriptions): the rows' string_views
/// point into constexpr objects of this type.
using FailureParamText = ParamText<120>;
constexpr FailureParamText param_text(std::initializer_list<std::string_view> parts) {
  return FailureParamText(parts);
}

namespace failure_params_detail {

/// Per actuator: its long name, the default effect of the "physical" profile and the lowest
/// command (THR travels [0, 1]).
struct ActuatorRow {
  std::string_view long_name;
  FailureEffect mode;
  float value_min;
  std::string_view value_range;
};
inline constexpr std::array<ActuatorRow, kActuatorCount> kActuatorRows{{
    {"Left aileron", FailureEffect::Random, -1.0F, "(normalised)"},
    {"Right aileron", FailureEffect::Random, -1.0F, "(normalised)"},
    {"Elevator", FailureEffect::Hold, -1.0F, "(normalised)"},
    {"Throttle", FailureEffect::Zero, 0.0F, "(0..1)"},
    {"Rudder", FailureEffect::HardOver, -1.0F, "(normalised)"},
}};
inline constexpr std::string_view kEffectList =
    "0 hold, 1 zero (float), 2 value, 3 hard-over, 4 random stuck, 5 LOE";

template <class F>
constexpr auto per_actuator(F f) {
  std::array<FailureParamText, kActuatorCount> out{};
  for (std::size_t i = 0; i < kActuatorCount; ++i) out[i] = f(i);
  return out;
}
inline constexpr auto kModeNames = per_actuator([](std::size_t i) {
  return param_text({"FW_AF_MODE_", kActuatorNames[i]});
});
inline constexpr auto kModeTexts = per_actuator([](std::size_t i) {
  return param_text({kActuatorRows[i].long_name, " failure effect: ", kEffectList});
});
inline constexpr auto kValueNames = per_actuator([](std::size_t i) {
  return param_text({"FW_AF_VAL_", kActuatorNames[i]});
});
inline constexpr auto kValueTexts = per_actuator([](std::size_t i) {
  return param_text(
      {kActuatorRows[i].long_name, " stuck command for effect 2 ", kActuatorRows[i].value_range});
});

constexpr ParamDef mode_row(std::size_t i) {
  return {kModeNames[i].view(),
          ParamType::Int32,
          static_cast<float>(static_cast<unsigned>(kActuatorRows[i].mode)),
          0.0F,
          kFailureModeMax,
          "",
          kModeTexts[i].view()};
}
constexpr ParamDef value_row(std::size_t i) {
  return {kValueNames[i].view(), ParamType::Float, 0.0F, kActuatorRows[i].value_min, 1.0F, "",
          kValueTexts[i].view()};
}

/// Per sensor: the default effect (an index into its kSensorEffectChoices), the magnitude
/// parameter's name, unit, default, maximum and meaning, and the mode parameter's text.
struct SensorRow {
  std::string_view mode_text;  ///< empty: one effect, no mode parameter
  std::uint8_t mode;
  std::string_view magnitude_name;
  std::string_view unit;
  float magnitude;
  float magnitude_max;
  std::string_view magnitude_text;
};
inline constexpr std::array<SensorRow, kSensorCount> kSensorRows{{
    {"GPS failure effect: 0 loss of fix, 1 position jump", 0, "FW_AF_GPS_JUMP", "m", 50.0F, 1000.0F,
     "GPS position jump (effect 1): this step north and east, signs drawn at onset"},
    {"Airspeed failure effect: 0 blocked pitot (stuck), 1 drift", 0, "FW_AF_ARSP_DRIFT", "m/s/s",
     0.5F, 10.0F, "Airspeed drift (effect 1): rate of change of the error, sign drawn at onset"},
    {"Barometer failure effect: 0 stuck, 1 drift", 0, "FW_AF_BARO_DRIFT", "m/s", 0.5F, 10.0F,
     "Barometer drift (effect 1): rate of change of the altitude error, sign drawn at onset"},
    {"", 0, "FW_AF_MAG_OFS", "gauss", 0.3F, 2.0F,
     "Magnetometer failure: this offset on each axis (a current loop), signs drawn at onset"},
    // FW_AF_GYRO_BIAS 0.02 rad/s: the largest bias jump tried that the onboard estimator flies
    // through on the rectangle at 40 m (seeds 1, 2, 3, 11, 17, 60 s after onset): its bias state
    // (sigma some 0.0005 rad/s in flight, EKF2_GYR_B_NOISE 1e-3 rad/s^2) learns a jump slowly, so
    // the attitude error grows until the GPS velocity leaves its gate and the filter dead
    // reckons on the biased gyro. Measured: 0.02 lowest 37.7 m, GPS velocity test ratio at
    // most 0.82 (always fused); 0.025 loses 3.6 m, ratio up to 1.6; 0.03 loses 7 m, ratio up to
    // 11; 0.04 loses 11 to 25 m and crashes 1 of 5; 0.05 (the default before) crashes all 5
    // some 25 s after onset.
    {"Gyro failure effect: 0 stuck, 1 bias jump", 1, "FW_AF_GYRO_BIAS", "rad/s", 0.02F, 1.0F,
     "Gyro bias jump (effect 1): this bias on each axis, signs drawn at onset"},
    {"Accelerometer failure effect: 0 stuck, 1 bias jump", 1, "FW_AF_ACC_BIAS", "m/s^2", 0.5F, 5.0F,
     "Accelerometer bias jump (effect 1): this bias on each axis, signs drawn at onset"},
}};

constexpr std::size_t sensor_mode_count() {
  std::size_t n = 0;
  for (const SensorRow& r : kSensorRows) n += r.mode_text.empty() ? 0U : 1U;
  return n;
}
inline constexpr std::array<FailureParamText, kSensorCount> kSensorModeNames = [] {
  std::array<FailureParamText, kSensorCount> out{};
  for (std::size_t i = 0; i < kSensorCount; ++i)
    out[i] = param_text({"FW_AF_MODE_", kSensorNames[i]});
  return out;
}();

template <std::size_t N>
constexpr bool texts_fit(const std::array<FailureParamText, N>& t) {
  for (const FailureParamText& x : t) {
    if (!x.ok()) return false;
  }
  return true;
}
static_assert(texts_fit(kModeNames) && texts_fit(kModeTexts) && texts_fit(kValueNames) &&
                  texts_fit(kValueTexts) && texts_fit(kSensorModeNames),
              "a generated failure parameter text is longer than its buffer");

}  // namespace failure_params_detail

/// Parameters of the compound failure model and injector. The defaults are the "physical" failure
/// profile (failure_profile.hpp; chosen from measurements, see sim/experiment/README.md). The
/// probabilities keep the seed module's names and defaults; integers are stored as float and are
/// exact up to 2^24 (hence FW_AF_SEED's max). The per-actuator rows are generated.
inline constexpr std::array<ParamDef, 22> kFailureParams = [] {
  namespace d = failure_params_detail;
  std::array<ParamDef, 22> t{{
      {"FW_AF_EN", ParamType::Int32, 1.0F, 0.0F, 1.0F, "",
       "Failure injection enabled (the RC switch still gates it); 0 = always pass-through"},
      {"FW_AF_LB_PROB", ParamType::Float, 0.3F, 0.0F, 1.0F, "",
       "Loop-back probability: stay in the current failure state at a step"},
      {"FW_AF_GS_PROB", ParamType::Float, 0.4F, 0.0F, 1.0F, "",
       "Probability of returning to ground (no failure) at a step; LB + GS <= 1"},
      {"FW_AF_TRANS_FREQ", ParamType::Float, 0.5F, 0.01F, 100.0F, "Hz",
       "Markov chain step rate after the switch turns on (the 2023 module: 1)"},
      {"FW_AF_MAX_ORDER", ParamType::Int32, 3.0F, 1.0F, 5.0F, "",
       "Most actuators failed at once (forbidden pairs cap it at 3)"},
      {"FW_AF_SEED", ParamType::Int32, 1.0F, 0.0F, 16777215.0F, "",
       "PRNG seed; the same seed gives the same failure sequence for every controller"},
      {"FW_AF_RC_CHAN", ParamType::Int32, 8.0F, 5.0F, 18.0F, "",
       "RC channel of the failure switch (1-based; 1-4 are the sticks)"},
      {"FW_AF_RC_THRESH", ParamType::Int32, 1500.0F, 900.0F, 2100.0F, "us",
       "Failure switch is on when the RC pulse is above this"},
  }};
  std::size_t k = 8;
  for (std::size_t i = 0; i < kActuatorCount; ++i) t[k++] = d::mode_row(i);
  for (std::size_t i = 0; i < kActuatorCount; ++i) t[k++] = d::value_row(i);
  t[k++] = {"FW_AF_STUCK_FRAC",
            ParamType::Float,
            0.5F,
            0.0F,
            1.0F,
            "",
            "Random stuck (effect 4): uniform within +/- this fraction of half travel about the "
            "centre"};
  t[k++] = {"FW_AF_LOE_K",
            ParamType::Float,
            0.5F,
            0.0F,
            1.0F,
            "",
            "Loss of effectiveness (effect 5): output = this factor * command (0 = none left)"};
  t[k++] = {"FW_AF_TABLE",
            ParamType::Int32,
            0.0F,
            0.0F,
            kFailureTableMax,
            "",
            "Transition table: 0 generated from the rules, 1 the 2023 module's 15-state table"};
  t[k++] = {"FW_AF_INJECT",
            ParamType::Int32,
            0.0F,
            0.0F,
            kFailureInjectMax,
            "",
            "Injection point: 0 actuators after the mixer, 1 control channels before it (2023 "
            "module)"};
  return t;
}();
static_assert(param_table_valid(kFailureParams));
// The generated per-actuator rows equal the hand-written ones they replaced (names, order, types,
// defaults, bounds, texts): parameter files and logs keep their rows.
static_assert(param_table_fingerprint(kFailureParams) == 0x6ddd27f72e790c1eULL,
              "kFailureParams changed: if on purpose, put the new fingerprint here");

/// Parameters of the joint chain (actuators and sensors) and the sensor injector, read with
/// kFailureParams (load_sensor_failure_config). FW_AF_SNS_EN = 0 keeps the actuator-only chain.
/// The per-sensor rows are generated.
inline constexpr std::size_t kSensorFailureParamCount =
    3 + failure_params_detail::sensor_mode_count() + kSensorCount;
inline constexpr std::array<ParamDef, kSensorFailureParamCount> kSensorFailureParams = [] {
  namespace d = failure_params_detail;
  std::array<ParamDef, kSensorFailureParamCount> t{{
      {"FW_AF_SNS_EN", ParamType::Int32, 0.0F, 0.0F, 1.0F, "",
       "Sensors join the failure chain (one chain over actuators and sensors); 0 = actuators only"},
      {"FW_AF_SNS_ORDER", ParamType::Int32, 3.0F, 1.0F, 11.0F, "",
       "Joint chain: most components (actuators and sensors) failed at once"},
      {"FW_AF_SNS_W", ParamType::Float, 1.0F, 0.0F, 100.0F, "",
       "Joint chain: a sensor's share of a step's failures relative to an actuator's"},
  }};
  std::size_t k = 3;
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    const d::SensorRow& r = d::kSensorRows[i];
    if (r.mode_text.empty()) continue;
    t[k++] = {d::kSensorModeNames[i].view(),
              ParamType::Int32,
              static_cast<float>(r.mode),
              0.0F,
              static_cast<float>(kSensorEffectChoices[i].count - 1U),
              "",
              r.mode_text};
  }
  for (std::size_t i = 0; i < kSensorCount; ++i) {
    const d::SensorRow& r = d::kSensorRows[i];
    t[k++] = {r.magnitude_name, ParamType::Float, r.magnitude,     0.0F,
              r.magnitude_max,  r.unit,           r.magnitude_text};
  }
  return t;
}();
static_assert(param_table_valid(kSensorFailureParams));

}  // namespace fc
