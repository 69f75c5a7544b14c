// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <string_view>

#include "shared/params/param_def.hpp"
#include "shared/params/param_rows.hpp"
#include "shared/rcac/rcac_axis.hpp"

namespace fc {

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

namespace detail {
/// One field of every channel: the angle and rate loops differ in some defaults and units.
struct RcacFieldRow {
  ParamType type = ParamType::Float;
  float angle_default = 0.0F;
  float rate_default = 0.0F;
  float min = 0.0F;
  float max = 0.0F;
  std::string_view angle_unit;
  std::string_view rate_unit;
  std::string_view description;  ///< after "<channel label>: "
};
/// In RcacParamField order. Defaults from the paper's table: angle loops P0 = 1, R_u = 0.001;
/// rate loops P0 = 1e-4, R_u = 0.1, alpha = 1; R_e = 1. Per-channel switches default on.
inline constexpr std::array<RcacFieldRow, kRcacParamFieldCount> kRcacFieldRows{{
    {ParamType::Int32, 1.0F, 1.0F, 0.0F, 1.0F, "", "", "RCAC switch (with FW_RCAC_EN)"},
    {ParamType::Float, 1.0F, 0.0001F, 1e-9F, 100.0F, "", "", "prior covariance P0 = P0 * I"},
    {ParamType::Float, 1.0F, 1.0F, 1e-6F, 1e6F, "", "", "retrospective error weight R_e"},
    {ParamType::Float, 0.001F, 0.1F, 0.0F, 1e6F, "", "", "control weight R_u (0: none)"},
    {ParamType::Float, 1.0F, 1.0F, 0.0F, 1.0F, "", "", "PID mixing, out = ALF * PID + u"},
    {ParamType::Float, 1.0F, 1.0F, 0.9F, 1.0F, "", "", "forgetting factor (1: none)"},
    {ParamType::Int32, -1.0F, -1.0F, -1.0F, 1.0F, "", "", "filter sign sigma, -1 or +1"},
    {ParamType::Int32, 15.0F, 15.0F, 1.0F, 15.0F, "", "", "terms 1 e, 2 integral, 4 diff, 8 ff"},
    {ParamType::Float, 1.0F, 1.0F, 0.0F, 10.0F, "rad/s", "", "|u| limit (0 < UMX)"},
    {ParamType::Float, 1.0F, 1.0F, 0.0F, 100.0F, "rad s", "rad", "|integral of e| limit"},
}};
/// Name code and description label of each channel, in RcacAxis order.
inline constexpr std::array<std::string_view, kRcacAxisCount> kRcacChannelCodes{"PTCH", "ROLL",
                                                                                "PR", "RR", "YR"};
inline constexpr std::array<std::string_view, kRcacAxisCount> kRcacChannelLabels{
    "pitch angle", "roll angle", "pitch rate", "roll rate", "yaw rate"};

constexpr std::size_t rcac_param_count() {
  return rcac_param_index(kRcacAxisCount - 1, RcacParamField::Imx) + 1;
}
/// The generated rows' names and descriptions, by kRcacParams index (0, FW_RCAC_EN, is written).
constexpr std::array<ParamRowText, rcac_param_count()> rcac_row_texts() {
  std::array<ParamRowText, rcac_param_count()> t{};
  for (std::size_t a = 0; a < kRcacAxisCount; ++a) {
    for (std::size_t f = 0; f < kRcacParamFieldCount; ++f) {
      const auto field = static_cast<RcacParamField>(f);
      if (!rcac_axis_has_alpha(a) && field == RcacParamField::Alf) continue;
      ParamRowText& r = t[rcac_param_index(a, field)];
      r.name = {"FW_RCAC_", kRcacChannelCodes[a], kRcacParamSuffix[f]};
      r.description = {kRcacChannelLabels[a], ": ", kRcacFieldRows[f].description};
    }
  }
  return t;
}
/// Built at compile time only: the table's strings point into the packed copy.
inline constexpr auto kRcacTextsUnpacked = rcac_row_texts();
inline constexpr auto kRcacTexts =
    pack_param_texts<packed_size(kRcacTextsUnpacked)>(kRcacTextsUnpacked);

constexpr std::array<ParamDef, rcac_param_count()> rcac_params() {
  std::array<ParamDef, rcac_param_count()> p{};
  p[0] = {"FW_RCAC_EN",
          ParamType::Int32,
          0.0F,
          0.0F,
          1.0F,
          "",
          "RCAC on all enabled channels (0: PX4 PID only)"};
  for (std::size_t a = 0; a < kRcacAxisCount; ++a) {
    const bool rate = rcac_axis_has_alpha(a);
    for (std::size_t f = 0; f < kRcacParamFieldCount; ++f) {
      const auto field = static_cast<RcacParamField>(f);
      if (!rate && field == RcacParamField::Alf) continue;
      const std::size_t i = rcac_param_index(a, field);
      const RcacFieldRow& row = kRcacFieldRows[f];
      p[i] = {kRcacTexts.name(i),
              row.type,
              rate ? row.rate_default : row.angle_default,
              row.min,
              row.max,
              rate ? row.rate_unit : row.angle_unit,
              kRcacTexts.description(i)};
    }
  }
  return p;
}

}  // namespace detail

/// RCAC parameters, PX4-style names. Layout: FW_RCAC_EN, then per channel (in RcacAxis order
/// PTCH, ROLL, PR, RR, YR) its entries in RcacParamField order, FW_RCAC_<code><suffix>: the angle
/// channels have no _ALF (the paper's angle-loop equations add u with no alpha), so 9 entries,
/// the rate channels 10. Generated from the field rows above. Per-channel switches default on,
/// the global FW_RCAC_EN off: the PX4 PID path is unchanged until RCAC is enabled.
inline constexpr std::array<ParamDef, detail::rcac_param_count()> kRcacParams =
    detail::rcac_params();
static_assert(param_texts_fit(detail::kRcacTextsUnpacked),
              "an RCAC parameter name or description is too long");
static_assert(param_table_valid(kRcacParams));
/// The table the generator replaced, field for field (names, order, defaults, bounds, units,
/// descriptions): parameter files and logs keep their names and indices. A change meant to be
/// made updates the constant (GCC's note "the comparison reduces to" gives the new value).
static_assert(kRcacParams.size() == 49 &&
                  param_table_fingerprint(kRcacParams) == 0x8f86e5ccf8059507ULL,
              "kRcacParams changed: parameter files and logs would change");

constexpr bool rcac_param_layout_valid() {
  if (kRcacParams[0].name != "FW_RCAC_EN") return false;
  for (std::size_t a = 0; a < kRcacAxisCount; ++a) {
    for (std::size_t f = 0; f < kRcacParamFieldCount; ++f) {
      if (!rcac_axis_has_alpha(a) && static_cast<RcacParamField>(f) == RcacParamField::Alf)
        continue;
      const std::string_view n =
          kRcacParams[rcac_param_index(a, static_cast<RcacParamField>(f))].name;
      const std::string_view head = "FW_RCAC_";
      const std::string_view code = detail::kRcacChannelCodes[a];
      if (n.substr(0, head.size()) != head) return false;
      if (n.substr(head.size(), code.size()) != code) return false;
      if (n.substr(head.size() + code.size()) != kRcacParamSuffix[f]) return false;
    }
  }
  return true;
}
static_assert(rcac_param_layout_valid(), "kRcacParams must follow the RcacParamField layout");

}  // namespace fc
