// SPDX-License-Identifier: MIT
#pragma once
// Families of parameter rows generated at compile time (one row per channel and field, e.g.
// FW_RCAC_<channel>_<field>, PWM_AUX_TRIM<n>): the names and descriptions are composed into
// fixed buffers that live in static storage, and the tables' string_views point into them.
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

#include "shared/params/param_def.hpp"

namespace fc {

/// Text of at most N characters composed from parts at compile time. A part that does not fit
/// makes the text invalid (ok() false, checked by the tables' static_asserts).
template <std::size_t N>
struct ParamText {
  std::array<char, N> chars{};
  std::size_t size = 0;
  bool overflow = false;

  constexpr ParamText() = default;
  constexpr ParamText(std::initializer_list<std::string_view> parts) {
    for (const std::string_view p : parts) append(p);
  }
  constexpr void append(std::string_view p) {
    for (const char c : p) {
      if (size == N) {
        overflow = true;
        return;
      }
      chars[size++] = c;
    }
  }
  constexpr void append_digit(std::size_t d) {
    append(std::string_view("0123456789").substr(d, 1));
  }
  /// Upper-cases the first character (a description that starts with a lower-case label).
  constexpr void capitalise() {
    if (size != 0 && chars[0] >= 'a' && chars[0] <= 'z')
      chars[0] = static_cast<char>(chars[0] - 'a' + 'A');
  }
  constexpr bool ok() const { return !overflow; }
  constexpr std::string_view view() const { return {chars.data(), size}; }
};

/// A generated row's name and description (the rest of its ParamDef is given whole).
struct ParamRowText {
  ParamText<kParamNameMax> name{};
  ParamText<64> description{};
};

/// Generated rows' texts packed end to end in one array of their exact size (flash is not spent
/// on each row's fixed buffers), read by row index.
template <std::size_t Chars, std::size_t Rows>
struct PackedParamTexts {
  std::array<char, Chars> chars{};
  /// Row i's name is [start[2i], start[2i + 1]), its description [start[2i + 1], start[2i + 2]).
  std::array<std::uint16_t, 2 * Rows + 1> start{};

  constexpr std::string_view name(std::size_t row) const { return slice(2 * row); }
  constexpr std::string_view description(std::size_t row) const { return slice(2 * row + 1); }

 private:
  constexpr std::string_view slice(std::size_t k) const {
    return {chars.data() + start[k], static_cast<std::size_t>(start[k + 1] - start[k])};
  }
};

/// Characters of all the rows' texts (the size to pack them into).
template <std::size_t Rows>
constexpr std::size_t packed_size(const std::array<ParamRowText, Rows>& t) {
  std::size_t n = 0;
  for (const ParamRowText& r : t) n += r.name.size + r.description.size;
  return n;
}

/// The rows' texts `t` packed into Chars = packed_size(t) characters.
template <std::size_t Chars, std::size_t Rows>
constexpr PackedParamTexts<Chars, Rows> pack_param_texts(const std::array<ParamRowText, Rows>& t) {
  PackedParamTexts<Chars, Rows> p{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < Rows; ++i) {
    p.start[2 * i] = static_cast<std::uint16_t>(n);
    for (std::size_t k = 0; k < t[i].name.size; ++k) p.chars[n++] = t[i].name.chars[k];
    p.start[2 * i + 1] = static_cast<std::uint16_t>(n);
    for (std::size_t k = 0; k < t[i].description.size; ++k)
      p.chars[n++] = t[i].description.chars[k];
  }
  p.start[2 * Rows] = static_cast<std::uint16_t>(n);
  return p;
}

/// Every text fitted its buffer (nothing was cut).
template <std::size_t Rows>
constexpr bool param_texts_fit(const std::array<ParamRowText, Rows>& t) {
  for (const ParamRowText& r : t) {
    if (!r.name.ok() || !r.description.ok()) return false;
  }
  return true;
}

/// FNV-1a over every field of every row, in order: a table's identity (names, order, types,
/// defaults, bounds, units, descriptions). A static_assert on it keeps a generated table equal to
/// the rows it replaced, so parameter files and logs keep their names and order.
template <std::size_t N>
constexpr std::uint64_t param_table_fingerprint(const std::array<ParamDef, N>& t) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  const auto byte = [&h](std::uint8_t b) {
    h ^= b;
    h *= 0x100000001b3ULL;
  };
  const auto text = [&](std::string_view s) {
    for (const char c : s) byte(static_cast<std::uint8_t>(c));
    byte(0);  // separator: "AB","C" differs from "A","BC"
  };
  const auto number = [&](float f) {
    const auto u = std::bit_cast<std::uint32_t>(f);
    for (int k = 0; k < 4; ++k) byte(static_cast<std::uint8_t>(u >> (8 * k)));
  };
  for (const ParamDef& d : t) {
    text(d.name);
    byte(static_cast<std::uint8_t>(d.type));
    number(d.default_value);
    number(d.min);
    number(d.max);
    text(d.unit);
    text(d.description);
  }
  return h;
}

}  // namespace fc
