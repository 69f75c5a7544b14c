// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

namespace fc::ulog {

/// Cursor that writes ULog fields little-endian and packed, in the order of the topic's format.
/// Bounded: a write past the end is dropped, and the static_assert beside each topic proves its
/// serialize() writes exactly the size its format declares.
class FieldWriter {
 public:
  constexpr explicit FieldWriter(std::span<std::uint8_t> out) : out_(out) {}

  constexpr FieldWriter& u8(std::uint8_t v) { return put(v, 1); }
  constexpr FieldWriter& boolean(bool v) { return put(v ? 1U : 0U, 1); }
  constexpr FieldWriter& u16(std::uint16_t v) { return put(v, 2); }
  constexpr FieldWriter& u32(std::uint32_t v) { return put(v, 4); }
  constexpr FieldWriter& i32(std::int32_t v) { return put(static_cast<std::uint32_t>(v), 4); }
  constexpr FieldWriter& u64(std::uint64_t v) { return put(v, 8); }
  constexpr FieldWriter& f32(float v) { return put(std::bit_cast<std::uint32_t>(v), 4); }

  template <std::size_t N>
  constexpr FieldWriter& f32(const std::array<float, N>& v) {
    for (float x : v) f32(x);
    return *this;
  }

  constexpr std::size_t position() const { return pos_; }

 private:
  constexpr FieldWriter& put(std::uint64_t v, std::size_t n) {
    for (std::size_t i = 0; i < n && pos_ < out_.size(); ++i) {
      out_[pos_++] = static_cast<std::uint8_t>(v >> (8U * i));
    }
    return *this;
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
};

}  // namespace fc::ulog
