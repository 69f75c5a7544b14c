// SPDX-License-Identifier: MIT
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fc {

enum class ParamType : std::uint8_t { Float, Int32 };

/// One entry of a parameter table: PX4 name, v1.10 default, unit and bounds.
/// Int32 parameters are stored as float; every PX4 integer parameter used here fits exactly in
/// 24 bits except the degE7 coordinates (NAV_DLL_CH_LAT and the like), exact to 128 degE7.
struct ParamDef {
  std::string_view name;  ///< PX4 name, at most 16 characters
  ParamType type = ParamType::Float;
  float default_value = 0.0F;
  float min = 0.0F;
  float max = 0.0F;
  std::string_view unit;  ///< e.g. "s", "m/s", "deg/s", "" for dimensionless
  std::string_view description;
};

inline constexpr std::size_t kParamNameMax = 16;  // PX4's limit (param_info_s name length)

/// Compile-time check of a module's table: names short and unique, defaults inside their bounds.
template <std::size_t N>
constexpr bool param_table_valid(const std::array<ParamDef, N>& t) {
  for (std::size_t i = 0; i < N; ++i) {
    if (t[i].name.empty() || t[i].name.size() > kParamNameMax) return false;
    if (!(t[i].min <= t[i].default_value && t[i].default_value <= t[i].max)) return false;
    for (std::size_t j = i + 1; j < N; ++j) {
      if (t[i].name == t[j].name) return false;
    }
  }
  return true;
}

/// Joins module tables into one (the application's registry).
template <std::size_t... N>
constexpr auto join_param_tables(const std::array<ParamDef, N>&... tables) {
  std::array<ParamDef, (N + ... + 0)> out{};
  std::size_t k = 0;
  ((std::copy(tables.begin(), tables.end(), out.begin() + static_cast<std::ptrdiff_t>(k)),
    k += tables.size()),
   ...);
  return out;
}

}  // namespace fc
