// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/mavlink/frame.hpp"
#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// Writes one MAVLink v2 frame (unsigned) into `out`: header, payload with trailing zeros trimmed
/// (at least one byte kept, as the reference implementation does), X.25 CRC with CRC_EXTRA.
/// Returns the frame length, or 0 if `out` is too small or the payload longer than 255 bytes.
std::size_t encode_frame(std::uint32_t msgid, std::uint8_t crc_extra,
                         std::span<const std::uint8_t> payload, std::uint8_t seq, LinkAddress from,
                         std::span<std::uint8_t> out);

/// Typed v2 encoder for one sender: owns the sequence number, which wraps at 256.
class FrameEncoder {
 public:
  constexpr explicit FrameEncoder(LinkAddress self) : self_(self) {}

  /// Encodes `m` into `out` (kMaxFrameLength bytes always suffice); 0 if `out` is too small.
  template <Message M>
  std::size_t encode(const M& m, std::span<std::uint8_t> out) {
    std::array<std::uint8_t, M::kLength> payload{};
    PayloadWriter w{payload};
    encode_payload(m, w);
    const std::size_t n = encode_frame(M::kId, M::kCrcExtra, payload, seq_, self_, out);
    if (n != 0) ++seq_;
    return n;
  }

  constexpr std::uint8_t next_sequence() const { return seq_; }
  constexpr LinkAddress address() const { return self_; }

 private:
  LinkAddress self_;
  std::uint8_t seq_ = 0;
};

}  // namespace fc::mavlink
