// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "shared/core/little_endian.hpp"

namespace fc::mavlink {

/// A MAVLink wire field: a fixed-width integer or float (its C++ type is its wire type), a char
/// of a char[N] field, or an array of either (uint16_t chan_raw[8], float param[7], char text[50]).
template <class T>
concept WireScalar = little_endian::Scalar<T> || std::same_as<T, char>;

/// Cursor that writes MAVLink fields little-endian into a fixed payload buffer, each as its type
/// (`w(m.seq, m.target_system, ...)`: a message's fields() list).
/// Writing past the end is a programming error in a message definition; the static_asserts beside
/// each message prove at compile time that every message writes exactly its declared length.
class PayloadWriter {
 private:
  // Defined ahead of its callers: clang 14 and 16 do not instantiate a member template in a
  // constant expression when an in-class member that uses it comes before its definition, and
  // the static_asserts beside each message need these cursors to be constant expressions.
  template <WireScalar T>
  constexpr void field(const T& v) {
    if constexpr (std::same_as<T, char>) {
      little_endian::store(out_, pos_, static_cast<std::uint8_t>(v));
    } else {
      little_endian::store(out_, pos_, v);
    }
  }
  template <WireScalar T, std::size_t N>
  constexpr void field(const std::array<T, N>& a) {
    for (const T& v : a) field(v);
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;

 public:
  constexpr explicit PayloadWriter(std::span<std::uint8_t> out) : out_(out) {}

  template <class... T>
  constexpr PayloadWriter& operator()(const T&... fields) {
    (field(fields), ...);
    return *this;
  }

  constexpr std::size_t position() const { return pos_; }
};

/// Cursor that reads little-endian fields from a zero-filled payload of the message's full length,
/// each as its type (the same fields() list as PayloadWriter).
class PayloadReader {
 private:
  // Ahead of its callers, as PayloadWriter::field.
  template <WireScalar T>
  constexpr void field(T& v) {
    if constexpr (std::same_as<T, char>) {
      v = static_cast<char>(little_endian::load<std::uint8_t>(in_, pos_));
    } else {
      v = little_endian::load<T>(in_, pos_);
    }
  }
  template <WireScalar T, std::size_t N>
  constexpr void field(std::array<T, N>& a) {
    for (T& v : a) field(v);
  }

  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;

 public:
  constexpr explicit PayloadReader(std::span<const std::uint8_t> in) : in_(in) {}

  template <class... T>
  constexpr PayloadReader& operator()(T&... fields) {
    (field(fields), ...);
    return *this;
  }
};

/// A message's payload: its fields() in wire order, the one list both directions use.
template <class M>
constexpr void encode_payload(const M& m, PayloadWriter& w) {
  M::fields(m, w);
}
template <class M>
constexpr M decode_payload(PayloadReader& r) {
  M m{};
  M::fields(m, r);
  return m;
}

/// Copies text into a fixed MAVLink char field; MAVLink strings are NUL-terminated only when
/// shorter.
template <std::size_t N>
constexpr std::array<char, N> to_char_field(std::string_view text) {
  std::array<char, N> out{};
  for (std::size_t i = 0; i < N && i < text.size(); ++i) out[i] = text[i];
  return out;
}

/// The text of a fixed char field, up to its first NUL.
template <std::size_t N>
constexpr std::string_view char_field_view(const std::array<char, N>& f) {
  std::size_t n = 0;
  while (n < N && f[n] != '\0') ++n;
  return {f.data(), n};
}

/// Number of bytes a message's fields() write (checked against its declared length at compile
/// time).
template <class Msg>
constexpr std::size_t encoded_length() {
  std::array<std::uint8_t, 255> buf{};
  PayloadWriter w{buf};
  encode_payload(Msg{}, w);
  return w.position();
}

}  // namespace fc::mavlink
