// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "shared/core/little_endian.hpp"

namespace fc::mavlink {

/// Cursor that writes MAVLink fields little-endian into a fixed payload buffer.
/// Writing past the end is a programming error in a message definition; the static_asserts beside
/// each message prove at compile time that every encode() writes exactly its declared length.
class PayloadWriter {
 private:
  // Defined ahead of its callers: clang 14 and 16 do not instantiate a member template in a
  // constant expression when an in-class member that uses it comes before its definition, and
  // the static_asserts beside each message need these cursors to be constant expressions.
  template <little_endian::Scalar T>
  constexpr PayloadWriter& put(T v) {
    little_endian::store(out_, pos_, v);
    return *this;
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;

 public:
  constexpr explicit PayloadWriter(std::span<std::uint8_t> out) : out_(out) {}

  constexpr PayloadWriter& u8(std::uint8_t v) { return put(v); }
  constexpr PayloadWriter& i8(std::int8_t v) { return put(v); }
  constexpr PayloadWriter& u16(std::uint16_t v) { return put(v); }
  constexpr PayloadWriter& i16(std::int16_t v) { return put(v); }
  constexpr PayloadWriter& u32(std::uint32_t v) { return put(v); }
  constexpr PayloadWriter& i32(std::int32_t v) { return put(v); }
  constexpr PayloadWriter& u64(std::uint64_t v) { return put(v); }
  constexpr PayloadWriter& f32(float v) { return put(v); }

  template <std::size_t N>
  constexpr PayloadWriter& chars(const std::array<char, N>& s) {
    for (char c : s) u8(static_cast<std::uint8_t>(c));
    return *this;
  }

  constexpr std::size_t position() const { return pos_; }
};

/// Cursor that reads little-endian fields from a zero-filled payload of the message's full length.
class PayloadReader {
 private:
  // Ahead of its callers, as PayloadWriter::put.
  template <little_endian::Scalar T>
  constexpr T get() {
    return little_endian::load<T>(in_, pos_);
  }

  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;

 public:
  constexpr explicit PayloadReader(std::span<const std::uint8_t> in) : in_(in) {}

  constexpr std::uint8_t u8() { return get<std::uint8_t>(); }
  constexpr std::int8_t i8() { return get<std::int8_t>(); }
  constexpr std::uint16_t u16() { return get<std::uint16_t>(); }
  constexpr std::int16_t i16() { return get<std::int16_t>(); }
  constexpr std::uint32_t u32() { return get<std::uint32_t>(); }
  constexpr std::int32_t i32() { return get<std::int32_t>(); }
  constexpr std::uint64_t u64() { return get<std::uint64_t>(); }
  constexpr float f32() { return get<float>(); }

  template <std::size_t N>
  constexpr void chars(std::array<char, N>& s) {
    for (char& c : s) c = static_cast<char>(u8());
  }
};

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

/// Number of bytes a message's encode() writes (checked against its declared length at compile
/// time).
template <class Msg>
constexpr std::size_t encoded_length() {
  std::array<std::uint8_t, 255> buf{};
  PayloadWriter w{buf};
  Msg{}.encode(w);
  return w.position();
}

}  // namespace fc::mavlink
