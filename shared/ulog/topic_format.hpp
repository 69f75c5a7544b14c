// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/field_writer.hpp"

namespace fc::ulog {

/// Size in bytes of a ULog basic type name, 0 if it is not one (nested types are not used here).
constexpr std::size_t basic_type_size(std::string_view t) {
  if (t == "int8_t" || t == "uint8_t" || t == "bool" || t == "char") return 1;
  if (t == "int16_t" || t == "uint16_t") return 2;
  if (t == "int32_t" || t == "uint32_t" || t == "float") return 4;
  if (t == "int64_t" || t == "uint64_t" || t == "double") return 8;
  return 0;
}

constexpr bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

constexpr bool is_identifier(std::string_view s) {
  if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
  for (char c : s) {
    if (!is_name_char(c)) return false;
  }
  return true;
}

/// The message name of a format "name:type field;type[n] field;...".
constexpr std::string_view format_name(std::string_view format) {
  const std::size_t colon = format.find(':');
  return colon == std::string_view::npos ? std::string_view{} : format.substr(0, colon);
}

/// Payload size of a ULog format of basic-type fields, or 0 if the format is malformed: no name,
/// a field without ';', an unknown type, a bad array length, a bad field name, or a first field
/// other than "uint64_t timestamp" (ULog requires it for every logged topic).
constexpr std::size_t format_payload_size(std::string_view format) {
  const std::size_t colon = format.find(':');
  if (colon == std::string_view::npos || !is_identifier(format.substr(0, colon))) return 0;
  std::string_view rest = format.substr(colon + 1);
  if (rest.empty()) return 0;
  std::size_t size = 0;
  bool first = true;
  while (!rest.empty()) {
    const std::size_t semi = rest.find(';');
    if (semi == std::string_view::npos) return 0;
    const std::string_view field = rest.substr(0, semi);
    rest = rest.substr(semi + 1);
    const std::size_t space = field.find(' ');
    if (space == std::string_view::npos) return 0;
    std::string_view type = field.substr(0, space);
    const std::string_view name = field.substr(space + 1);
    if (!is_identifier(name)) return 0;
    std::size_t count = 1;
    if (const std::size_t br = type.find('['); br != std::string_view::npos) {
      if (type.back() != ']' || br + 2 >= type.size()) return 0;
      count = 0;
      for (char c : type.substr(br + 1, type.size() - br - 2)) {
        if (c < '0' || c > '9') return 0;
        count = count * 10 + static_cast<std::size_t>(c - '0');
      }
      if (count == 0) return 0;
      type = type.substr(0, br);
    }
    const std::size_t element = basic_type_size(type);
    if (element == 0) return 0;
    if (first && (field != "uint64_t timestamp")) return 0;
    first = false;
    size += element * count;
  }
  return size;
}

/// A topic we log: its name, its 'F' format, its packed size, and a serializer in format order.
template <class T>
concept Topic = requires(const T& t, FieldWriter& w) {
  { T::kName } -> std::convertible_to<std::string_view>;
  { T::kFormat } -> std::convertible_to<std::string_view>;
  { T::kSize } -> std::convertible_to<std::size_t>;
  { t.timestamp } -> std::convertible_to<std::uint64_t>;
  t.serialize(w);
};

/// Bytes a topic's serialize() writes.
template <class T>
constexpr std::size_t serialized_size() {
  std::array<std::uint8_t, 512> buf{};
  FieldWriter w{buf};
  T{}.serialize(w);
  return w.position();
}

/// Compile-time proof that a topic's format, name, size and serializer agree.
template <Topic T>
constexpr bool topic_consistent() {
  return format_name(T::kFormat) == T::kName && format_payload_size(T::kFormat) == T::kSize &&
         serialized_size<T>() == T::kSize;
}

}  // namespace fc::ulog
