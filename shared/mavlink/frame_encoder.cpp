// SPDX-License-Identifier: MIT
#include "shared/mavlink/frame_encoder.hpp"

#include "shared/mavlink/crc_x25.hpp"

namespace fc::mavlink {

std::size_t encode_frame(std::uint32_t msgid, std::uint8_t crc_extra,
                         std::span<const std::uint8_t> payload, std::uint8_t seq, LinkAddress from,
                         std::span<std::uint8_t> out) {
  if (payload.size() > kMaxPayloadLength || msgid > 0xFFFFFFU) return 0;
  std::size_t len = payload.size();
  while (len > 1 && payload[len - 1] == 0) --len;
  const std::size_t total = kHeaderLengthV2 + len + kChecksumLength;
  if (out.size() < total) return 0;

  out[0] = kMagicV2;
  out[1] = static_cast<std::uint8_t>(len);
  out[2] = 0;  // incompat_flags: unsigned
  out[3] = 0;  // compat_flags
  out[4] = seq;
  out[5] = from.system_id;
  out[6] = from.component_id;
  out[7] = static_cast<std::uint8_t>(msgid);
  out[8] = static_cast<std::uint8_t>(msgid >> 8);
  out[9] = static_cast<std::uint8_t>(msgid >> 16);
  for (std::size_t i = 0; i < len; ++i) out[kHeaderLengthV2 + i] = payload[i];

  CrcX25 crc;
  crc.add(out.subspan(1, kHeaderLengthV2 - 1 + len));
  crc.add(crc_extra);
  out[kHeaderLengthV2 + len] = static_cast<std::uint8_t>(crc.value());
  out[kHeaderLengthV2 + len + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
  return total;
}

}  // namespace fc::mavlink
