// SPDX-License-Identifier: MIT
#include "shared/mavlink/parser.hpp"

#include <algorithm>

#include "shared/mavlink/crc_x25.hpp"
#include "shared/mavlink/message_catalog.hpp"

namespace fc::mavlink {
namespace {

constexpr bool is_magic(std::uint8_t b) {
  return b == kMagicV2 || b == kMagicV1;
}

}  // namespace

const Frame* Parser::push(std::uint8_t byte) {
  ++stats_.bytes;
  // Nothing buffered and not a start of frame: the common garbage case costs nothing more.
  if (n_ == 0 && !is_magic(byte)) {
    ++stats_.garbage_bytes;
    return nullptr;
  }
  // Cannot happen while poll() leaves the buffer short of a frame; kept so no input can overflow
  // it.
  if (n_ == buf_.size()) discard_to_next_magic();
  buf_[n_++] = byte;
  // Inside a frame whose header was already checked: nothing to decide until its last byte.
  if (n_ < expected_) return nullptr;
  return poll();
}

const Frame* Parser::poll() {
  while (n_ > 0) {
    if (!is_magic(buf_[0])) {
      discard_to_next_magic();
      continue;
    }
    std::size_t frame_length = 0;
    switch (examine(frame_length)) {
      case Verdict::NeedMore:
        return nullptr;
      case Verdict::Reject:
        discard_to_next_magic();
        break;
      case Verdict::Accept:
        take_frame(frame_length);
        return &frame_;
    }
  }
  return nullptr;
}

Parser::Verdict Parser::examine(std::size_t& frame_length) {
  const bool v2 = buf_[0] == kMagicV2;
  const std::size_t header = v2 ? kHeaderLengthV2 : kHeaderLengthV1;
  if (v2 && n_ >= 3 && (buf_[2] & ~kIncompatSigned) != 0) {
    ++stats_.bad_incompat_flags;
    return Verdict::Reject;
  }
  if (n_ < header) return Verdict::NeedMore;

  const std::size_t len = buf_[1];
  const std::uint32_t msgid =
      v2 ? (static_cast<std::uint32_t>(buf_[7]) | (static_cast<std::uint32_t>(buf_[8]) << 8) |
            (static_cast<std::uint32_t>(buf_[9]) << 16))
         : buf_[5];
  const MessageInfo* info = find_message(msgid);
  if (info == nullptr) {
    ++stats_.unknown_msgid;
    return Verdict::Reject;
  }
  // v2 may trim trailing zeros but never exceed the full length; v1 carries exactly the base
  // fields.
  if (v2 ? len > info->length : len != info->base_length) {
    ++stats_.bad_length;
    return Verdict::Reject;
  }
  const bool is_signed = v2 && (buf_[2] & kIncompatSigned) != 0;
  frame_length = header + len + kChecksumLength + (is_signed ? kSignatureLength : 0);
  if (n_ < frame_length) {
    expected_ = frame_length;
    return Verdict::NeedMore;
  }

  CrcX25 crc;
  crc.add(std::span<const std::uint8_t>(buf_.data() + 1, header - 1 + len));
  crc.add(info->crc_extra);
  const std::uint16_t wire =
      static_cast<std::uint16_t>(buf_[header + len] | (buf_[header + len + 1] << 8));
  if (wire != crc.value()) {
    ++stats_.crc_errors;
    return Verdict::Reject;
  }
  return Verdict::Accept;
}

void Parser::take_frame(std::size_t frame_length) {
  const bool v2 = buf_[0] == kMagicV2;
  const std::size_t header = v2 ? kHeaderLengthV2 : kHeaderLengthV1;
  const std::size_t len = buf_[1];
  frame_.version = v2 ? 2 : 1;
  frame_.is_signed = v2 && (buf_[2] & kIncompatSigned) != 0;
  frame_.seq = buf_[v2 ? 4 : 2];
  frame_.source.system_id = buf_[v2 ? 5 : 3];
  frame_.source.component_id = buf_[v2 ? 6 : 4];
  frame_.msgid =
      v2 ? (static_cast<std::uint32_t>(buf_[7]) | (static_cast<std::uint32_t>(buf_[8]) << 8) |
            (static_cast<std::uint32_t>(buf_[9]) << 16))
         : buf_[5];
  frame_.payload_length = static_cast<std::uint8_t>(len);
  std::copy_n(buf_.begin() + static_cast<std::ptrdiff_t>(header), len, frame_.payload.begin());
  std::fill(frame_.payload.begin() + static_cast<std::ptrdiff_t>(len), frame_.payload.end(),
            std::uint8_t{0});

  ++stats_.frames;
  if (!v2) ++stats_.frames_v1;
  if (frame_.is_signed) ++stats_.frames_signed;
  // Accepted bytes are not garbage: remove them without counting.
  std::copy(buf_.begin() + static_cast<std::ptrdiff_t>(frame_length),
            buf_.begin() + static_cast<std::ptrdiff_t>(n_), buf_.begin());
  n_ -= frame_length;
  expected_ = 0;
}

void Parser::discard(std::size_t count) {
  expected_ = 0;
  stats_.garbage_bytes += static_cast<std::uint32_t>(count);
  std::copy(buf_.begin() + static_cast<std::ptrdiff_t>(count),
            buf_.begin() + static_cast<std::ptrdiff_t>(n_), buf_.begin());
  n_ -= count;
}

void Parser::discard_to_next_magic() {
  std::size_t k = 1;
  while (k < n_ && !is_magic(buf_[k])) ++k;
  discard(k);
}

}  // namespace fc::mavlink
