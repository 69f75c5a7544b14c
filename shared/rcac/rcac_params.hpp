// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <string_view>

#include "shared/params/param_def.hpp"

namespace fc {

/// RCAC parameters, PX4-style names. Layout: FW_RCAC_EN, then per channel (in RcacAxis order
/// PTCH, ROLL, PR, RR, YR) its entries in RcacParamField order: the angle channels have no _ALF
/// (the paper's angle-loop equations add u with no alpha), so 9 entries, the rate channels 10.
/// Defaults from the paper's table: angle loops P0 = 1, R_u = 0.001; rate loops P0 = 1e-4,
/// R_u = 0.1, alpha = 1; R_e = 1.
/// Per-channel switches default on, the global FW_RCAC_EN off: the PX4 PID path is unchanged
/// until RCAC is enabled.
inline constexpr std::array<ParamDef, 49> kRcacParams{{
    {"FW_RCAC_EN", ParamType::Int32, 0.0F, 0.0F, 1.0F, "",
     "RCAC on all enabled channels (0: PX4 PID only)"},
    {"FW_RCAC_PTCH_SW", ParamType::Int32, 1.0F, 0.0F, 1.0F, "",
     "pitch angle: RCAC switch (with FW_RCAC_EN)"},
    {"FW_RCAC_PTCH_P0", ParamType::Float, 1.0F, 1e-9F, 100.0F, "",
     "pitch angle: prior covariance P0 = P0 * I"},
    {"FW_RCAC_PTCH_RE", ParamType::Float, 1.0F, 1e-6F, 1e6F, "",
     "pitch angle: retrospective error weight R_e"},
    {"FW_RCAC_PTCH_RU", ParamType::Float, 0.001F, 0.0F, 1e6F, "",
     "pitch angle: control weight R_u (0: none)"},
    {"FW_RCAC_PTCH_LAM", ParamType::Float, 1.0F, 0.9F, 1.0F, "",
     "pitch angle: forgetting factor (1: none)"},
    {"FW_RCAC_PTCH_SIG", ParamType::Int32, -1.0F, -1.0F, 1.0F, "",
     "pitch angle: filter sign sigma, -1 or +1"},
    {"FW_RCAC_PTCH_TRM", ParamType::Int32, 15.0F, 1.0F, 15.0F, "",
     "pitch angle: terms 1 e, 2 integral, 4 diff, 8 ff"},
    {"FW_RCAC_PTCH_UMX", ParamType::Float, 1.0F, 0.0F, 10.0F, "rad/s",
     "pitch angle: |u| limit (0 < UMX)"},
    {"FW_RCAC_PTCH_IMX", ParamType::Float, 1.0F, 0.0F, 100.0F, "rad s",
     "pitch angle: |integral of e| limit"},
    {"FW_RCAC_ROLL_SW", ParamType::Int32, 1.0F, 0.0F, 1.0F, "",
     "roll angle: RCAC switch (with FW_RCAC_EN)"},
    {"FW_RCAC_ROLL_P0", ParamType::Float, 1.0F, 1e-9F, 100.0F, "",
     "roll angle: prior covariance P0 = P0 * I"},
    {"FW_RCAC_ROLL_RE", ParamType::Float, 1.0F, 1e-6F, 1e6F, "",
     "roll angle: retrospective error weight R_e"},
    {"FW_RCAC_ROLL_RU", ParamType::Float, 0.001F, 0.0F, 1e6F, "",
     "roll angle: control weight R_u (0: none)"},
    {"FW_RCAC_ROLL_LAM", ParamType::Float, 1.0F, 0.9F, 1.0F, "",
     "roll angle: forgetting factor (1: none)"},
    {"FW_RCAC_ROLL_SIG", ParamType::Int32, -1.0F, -1.0F, 1.0F, "",
     "roll angle: filter sign sigma, -1 or +1"},
    {"FW_RCAC_ROLL_TRM", ParamType::Int32, 15.0F, 1.0F, 15.0F, "",
     "roll angle: terms 1 e, 2 integral, 4 diff, 8 ff"},
    {"FW_RCAC_ROLL_UMX", ParamType::Float, 1.0F, 0.0F, 10.0F, "rad/s",
     "roll angle: |u| limit (0 < UMX)"},
    {"FW_RCAC_ROLL_IMX", ParamType::Float, 1.0F, 0.0F, 100.0F, "rad s",
     "roll angle: |integral of e| limit"},
    {"FW_RCAC_PR_SW", ParamType::Int32, 1.0F, 0.0F, 1.0F, "",
     "pitch rate: RCAC switch (with FW_RCAC_EN)"},
    {"FW_RCAC_PR_P0", ParamType::Float, 0.0001F, 1e-9F, 100.0F, "",
     "pitch rate: prior covariance P0 = P0 * I"},
    {"FW_RCAC_PR_RE", ParamType::Float, 1.0F, 1e-6F, 1e6F, "",
     "pitch rate: retrospective error weight R_e"},
    {"FW_RCAC_PR_RU", ParamType::Float, 0.1F, 0.0F, 1e6F, "",
     "pitch rate: control weight R_u (0: none)"},
    {"FW_RCAC_PR_ALF", ParamType::Float, 1.0F, 0.0F, 1.0F, "",
     "pitch rate: PID mixing, out = ALF * PID + u"},
    {"FW_RCAC_PR_LAM", ParamType::Float, 1.0F, 0.9F, 1.0F, "",
     "pitch rate: forgetting factor (1: none)"},
    {"FW_RCAC_PR_SIG", ParamType::Int32, -1.0F, -1.0F, 1.0F, "",
     "pitch rate: filter sign sigma, -1 or +1"},
    {"FW_RCAC_PR_TRM", ParamType::Int32, 15.0F, 1.0F, 15.0F, "",
     "pitch rate: terms 1 e, 2 integral, 4 diff, 8 ff"},
    {"FW_RCAC_PR_UMX", ParamType::Float, 1.0F, 0.0F, 10.0F, "", "pitch rate: |u| limit (0 < UMX)"},
    {"FW_RCAC_PR_IMX", ParamType::Float, 1.0F, 0.0F, 100.0F, "rad",
     "pitch rate: |integral of e| limit"},
    {"FW_RCAC_RR_SW", ParamType::Int32, 1.0F, 0.0F, 1.0F, "",
     "roll rate: RCAC switch (with FW_RCAC_EN)"},
    {"FW_RCAC_RR_P0", ParamType::Float, 0.0001F, 1e-9F, 100.0F, "",
     "roll rate: prior covariance P0 = P0 * I"},
    {"FW_RCAC_RR_RE", ParamType::Float, 1.0F, 1e-6F, 1e6F, "",
     "roll rate: retrospective error weight R_e"},
    {"FW_RCAC_RR_RU", ParamType::Float, 0.1F, 0.0F, 1e6F, "",
     "roll rate: control weight R_u (0: none)"},
    {"FW_RCAC_RR_ALF", ParamType::Float, 1.0F, 0.0F, 1.0F, "",
     "roll rate: PID mixing, out = ALF * PID + u"},
    {"FW_RCAC_RR_LAM", ParamType::Float, 1.0F, 0.9F, 1.0F, "",
     "roll rate: forgetting factor (1: none)"},
    {"FW_RCAC_RR_SIG", ParamType::Int32, -1.0F, -1.0F, 1.0F, "",
     "roll rate: filter sign sigma, -1 or +1"},
    {"FW_RCAC_RR_TRM", ParamType::Int32, 15.0F, 1.0F, 15.0F, "",
     "roll rate: terms 1 e, 2 integral, 4 diff, 8 ff"},
    {"FW_RCAC_RR_UMX", ParamType::Float, 1.0F, 0.0F, 10.0F, "", "roll rate: |u| limit (0 < UMX)"},
    {"FW_RCAC_RR_IMX", ParamType::Float, 1.0F, 0.0F, 100.0F, "rad",
     "roll rate: |integral of e| limit"},
    {"FW_RCAC_YR_SW", ParamType::Int32, 1.0F, 0.0F, 1.0F, "",
     "yaw rate: RCAC switch (with FW_RCAC_EN)"},
    {"FW_RCAC_YR_P0", ParamType::Float, 0.0001F, 1e-9F, 100.0F, "",
     "yaw rate: prior covariance P0 = P0 * I"},
    {"FW_RCAC_YR_RE", ParamType::Float, 1.0F, 1e-6F, 1e6F, "",
     "yaw rate: retrospective error weight R_e"},
    {"FW_RCAC_YR_RU", ParamType::Float, 0.1F, 0.0F, 1e6F, "",
     "yaw rate: control weight R_u (0: none)"},
    {"FW_RCAC_YR_ALF", ParamType::Float, 1.0F, 0.0F, 1.0F, "",
     "yaw rate: PID mixing, out = ALF * PID + u"},
    {"FW_RCAC_YR_LAM", ParamType::Float, 1.0F, 0.9F, 1.0F, "",
     "yaw rate: forgetting factor (1: none)"},
    {"FW_RCAC_YR_SIG", ParamType::Int32, -1.0F, -1.0F, 1.0F, "",
     "yaw rate: filter sign sigma, -1 or +1"},
    {"FW_RCAC_YR_TRM", ParamType::Int32, 15.0F, 1.0F, 15.0F, "",
     "yaw rate: terms 1 e, 2 integral, 4 diff, 8 ff"},
    {"FW_RCAC_YR_UMX", ParamType::Float, 1.0F, 0.0F, 10.0F, "", "yaw rate: |u| limit (0 < UMX)"},
    {"FW_RCAC_YR_IMX", ParamType::Float, 1.0F, 0.0F, 100.0F, "rad",
     "yaw rate: |integral of e| limit"},
}};
static_assert(param_table_valid(kRcacParams));

/// Order of a channel's entries in kRcacParams (Alf only on the rate channels).
enum class RcacParamField : std::size_t { Sw, P0, Re, Ru, Alf, Lam, Sig, Trm, Umx, Imx };
inline constexpr std::size_t kRcacParamFieldCount = 10;
inline constexpr std::array<std::string_view, kRcacParamFieldCount> kRcacParamSuffix{
    "_SW", "_P0", "_RE", "_RU", "_ALF", "_LAM", "_SIG", "_TRM", "_UMX", "_IMX"};

/// Whether channel `axis` (0..4, RcacAxis order) has an _ALF: only the rate loops mix
/// out = alpha * PID + u; the angle loops add u to the PID's Euler-rate setpoint.
constexpr bool rcac_axis_has_alpha(std::size_t axis) {
  return axis >= 2;
}
constexpr std::size_t rcac_field_count(std::size_t axis) {
  return rcac_axis_has_alpha(axis) ? kRcacParamFieldCount : kRcacParamFieldCount - 1;
}

/// Index in kRcacParams of channel `axis` (0..4, RcacAxis order), field `f`. Precondition:
/// f != Alf unless rcac_axis_has_alpha(axis).
constexpr std::size_t rcac_param_index(std::size_t axis, RcacParamField f) {
  std::size_t base = 1;
  for (std::size_t a = 0; a < axis; ++a) base += rcac_field_count(a);
  std::size_t offset = static_cast<std::size_t>(f);
  if (!rcac_axis_has_alpha(axis) && f > RcacParamField::Alf) --offset;
  return base + offset;
}

constexpr bool rcac_param_layout_valid() {
  constexpr std::array<std::string_view, 5> codes{"PTCH", "ROLL", "PR", "RR", "YR"};
  if (kRcacParams[0].name != "FW_RCAC_EN") return false;
  if (rcac_param_index(codes.size() - 1, RcacParamField::Imx) + 1 != kRcacParams.size())
    return false;
  for (std::size_t a = 0; a < codes.size(); ++a) {
    for (std::size_t f = 0; f < kRcacParamFieldCount; ++f) {
      if (!rcac_axis_has_alpha(a) && static_cast<RcacParamField>(f) == RcacParamField::Alf)
        continue;
      const std::string_view n =
          kRcacParams[rcac_param_index(a, static_cast<RcacParamField>(f))].name;
      const std::string_view head = "FW_RCAC_";
      if (n.substr(0, head.size()) != head) return false;
      if (n.substr(head.size(), codes[a].size()) != codes[a]) return false;
      if (n.substr(head.size() + codes[a].size()) != kRcacParamSuffix[f]) return false;
    }
  }
  return true;
}
static_assert(rcac_param_layout_valid(), "kRcacParams must follow the RcacParamField layout");

}  // namespace fc
