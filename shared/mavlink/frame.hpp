// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kMagicV1 = 0xFE;
inline constexpr std::size_t kHeaderLengthV2 = 10;  ///< magic .. msgid[2]
inline constexpr std::size_t kHeaderLengthV1 = 6;   ///< magic .. msgid
inline constexpr std::size_t kChecksumLength = 2;
inline constexpr std::size_t kSignatureLength = 13;
inline constexpr std::size_t kMaxPayloadLength = 255;
inline constexpr std::size_t kMaxFrameLength =
    kHeaderLengthV2 + kMaxPayloadLength + kChecksumLength + kSignatureLength;  // 280
inline constexpr std::uint8_t kIncompatSigned = 0x01;

/// Who sends a frame (MAVLink system and component ids).
struct LinkAddress {
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 1;
};

/// One received, checked frame. The payload is zero-filled past the received length, so a
/// truncated v2 payload (and a v1 payload without extensions) decodes exactly like a full one.
struct Frame {
  std::uint32_t msgid = 0;
  std::uint8_t seq = 0;
  LinkAddress source{};
  std::uint8_t version = 2;         ///< 1 or 2
  bool is_signed = false;           ///< the signature was present and skipped, not verified
  std::uint8_t payload_length = 0;  ///< bytes on the wire, before zero-fill
  std::array<std::uint8_t, kMaxPayloadLength> payload{};
};

/// The typed message in a frame, or nothing if the frame carries another message id.
template <Message M>
constexpr std::optional<M> decode(const Frame& f) {
  if (f.msgid != M::kId) return std::nullopt;
  PayloadReader r{std::span<const std::uint8_t>(f.payload.data(), M::kLength)};
  return decode_payload<M>(r);
}

}  // namespace fc::mavlink
