// SPDX-License-Identifier: MIT
#pragma once
#include <bit>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

namespace fc::little_endian {

/// What the wire and log formats (MAVLink, ULog) carry: fixed-width integers and IEEE-754 floats.
/// bool is left out on purpose: its encoding (one byte, 0 or 1) is the format's choice.
template <class T>
concept Scalar = (std::integral<T> && !std::same_as<T, bool> &&
                  (sizeof(T) == 1 || sizeof(T) == 2 || sizeof(T) == 4 || sizeof(T) == 8)) ||
                 std::same_as<T, float> || std::same_as<T, double>;

namespace detail {
template <std::size_t N>
struct UintOfSize;
template <>
struct UintOfSize<1> {
  using type = std::uint8_t;
};
template <>
struct UintOfSize<2> {
  using type = std::uint16_t;
};
template <>
struct UintOfSize<4> {
  using type = std::uint32_t;
};
template <>
struct UintOfSize<8> {
  using type = std::uint64_t;
};
}  // namespace detail

/// The unsigned integer that holds T's bytes.
template <Scalar T>
using Bits = typename detail::UintOfSize<sizeof(T)>::type;

static_assert(sizeof(float) == 4 && sizeof(double) == 8);  // IEEE-754 binary32/binary64 assumed

/// T's bit pattern: two's complement for signed integers, IEEE-754 for floats.
template <Scalar T>
constexpr Bits<T> to_bits(T v) {
  if constexpr (std::floating_point<T>) {
    return std::bit_cast<Bits<T>>(v);
  } else {
    return static_cast<Bits<T>>(v);
  }
}

template <Scalar T>
constexpr T from_bits(Bits<T> b) {
  if constexpr (std::floating_point<T>) {
    return std::bit_cast<T>(b);
  } else {
    return static_cast<T>(b);
  }
}

/// Writes v least significant byte first at out[pos], out[pos + 1], ... as far as `out` reaches
/// (bounded cursors drop what does not fit) and advances `pos` past the bytes written. Shifts, not
/// memcpy, so the result does not depend on the machine's byte order and works in constant
/// expressions. The bound is checked per byte, as the cursors always did: one min() bound up front
/// made GCC 12 warn (-Wstringop-overflow) on fully inlined message encoders.
template <Scalar T>
constexpr void store(std::span<std::uint8_t> out, std::size_t& pos, T v) {
  const Bits<T> bits = to_bits(v);
  for (std::size_t i = 0; i < sizeof(T) && pos < out.size(); ++i) {
    out[pos++] = static_cast<std::uint8_t>(bits >> (8U * i));
  }
}

/// Reads a T stored least significant byte first at in[pos], ... and advances `pos` past the bytes
/// read; bytes past the end of `in` read as zero (MAVLink v2 truncates a payload's trailing zeros).
template <Scalar T>
constexpr T load(std::span<const std::uint8_t> in, std::size_t& pos) {
  Bits<T> bits = 0;
  for (std::size_t i = 0; i < sizeof(T) && pos < in.size(); ++i) {
    bits = static_cast<Bits<T>>(bits | (static_cast<Bits<T>>(in[pos++]) << (8U * i)));
  }
  return from_bits<T>(bits);
}

/// store() at the start of `out`; returns the number of bytes written.
template <Scalar T>
constexpr std::size_t store(std::span<std::uint8_t> out, T v) {
  std::size_t n = 0;
  store(out, n, v);
  return n;
}

/// load() from the start of `in`.
template <Scalar T>
constexpr T load(std::span<const std::uint8_t> in) {
  std::size_t pos = 0;
  return load<T>(in, pos);
}

}  // namespace fc::little_endian
