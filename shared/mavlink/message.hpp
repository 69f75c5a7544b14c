// SPDX-License-Identifier: MIT
#pragma once
#include <concepts>
#include <cstddef>
#include <cstdint>

#include "shared/mavlink/payload_codec.hpp"

namespace fc::mavlink {

/// What every typed message provides: id, CRC_EXTRA (from common.xml's field list), base length (v1
/// fields), full length (with extensions), and field-by-field encode/decode in wire order.
template <class M>
concept Message = requires(const M& m, PayloadWriter& w, PayloadReader& r) {
  { M::kId } -> std::convertible_to<std::uint32_t>;
  { M::kCrcExtra } -> std::convertible_to<std::uint8_t>;
  { M::kBaseLength } -> std::convertible_to<std::size_t>;
  { M::kLength } -> std::convertible_to<std::size_t>;
  m.encode(w);
  { M::decode(r) } -> std::same_as<M>;
};

}  // namespace fc::mavlink
