// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/core/little_endian.hpp"

namespace fc::ulog {

/// Cursor that writes ULog fields little-endian and packed, in the order of the topic's format.
/// Bounded: a write past the end is dropped, and the static_assert beside each topic proves its
/// serialize() writes exactly the size its format declares.
class FieldWriter {
 private:
  // Defined ahead of its callers: clang 14 and 16 do not instantiate a member template in a
  // constant expression when an in-class member that uses it comes before its definition, and
  // the static_assert beside each topic needs this cursor to be a constant expression.
  template <little_endian::Scalar T>
  constexpr FieldWriter& put(T v) {
    little_endian::store(out_, pos_, v);
    return *this;
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;

 public:
  constexpr explicit FieldWriter(std::span<std::uint8_t> out) : out_(out) {}

  constexpr FieldWriter& u8(std::uint8_t v) { return put(v); }
  // ULog's bool is one byte, 0 or 1.
  constexpr FieldWriter& boolean(bool v) { return put(static_cast<std::uint8_t>(v ? 1U : 0U)); }
  constexpr FieldWriter& u16(std::uint16_t v) { return put(v); }
  constexpr FieldWriter& u32(std::uint32_t v) { return put(v); }
  constexpr FieldWriter& i32(std::int32_t v) { return put(v); }
  constexpr FieldWriter& u64(std::uint64_t v) { return put(v); }
  constexpr FieldWriter& f32(float v) { return put(v); }
  constexpr FieldWriter& f64(double v) { return put(v); }

  template <std::size_t N>
  constexpr FieldWriter& f32(const std::array<float, N>& v) {
    for (float x : v) f32(x);
    return *this;
  }

  constexpr std::size_t position() const { return pos_; }
};

}  // namespace fc::ulog
