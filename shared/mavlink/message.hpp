// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstddef>
#include <cstdint>

#include "shared/mavlink/payload_codec.hpp"

namespace fc::mavlink {

/// What every typed message provides: id, CRC_EXTRA (from common.xml's field list), base length (v1
/// fields), full length (with extensions), and its fields in wire order, listed once in
/// `static constexpr void fields(auto& m, auto& io) { io(m.a, m.b, ...); }`: encode_payload and
/// decode_payload (payload_codec.hpp) both walk that list, so the two directions cannot disagree.
template <class M>
concept Message = std::default_initializable<M> &&
    requires(const M& m, M& out, PayloadWriter& w, PayloadReader& r) {
  { M::kId } -> std::convertible_to<std::uint32_t>;
  { M::kCrcExtra } -> std::convertible_to<std::uint8_t>;
  { M::kBaseLength } -> std::convertible_to<std::size_t>;
  { M::kLength } -> std::convertible_to<std::size_t>;
  M::fields(m, w);
  M::fields(out, r);
};

}  // namespace fc::mavlink
