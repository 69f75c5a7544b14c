// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "shared/mavlink/frame.hpp"

namespace fc::mavlink {

/// What the parser saw. Every byte pushed ends up either in an accepted frame or in garbage_bytes.
struct ParserStats {
  std::uint32_t bytes = 0;          ///< bytes pushed
  std::uint32_t frames = 0;         ///< frames accepted (v1 and v2)
  std::uint32_t frames_v1 = 0;      ///< of which MAVLink v1 (0xFE)
  std::uint32_t frames_signed = 0;  ///< of which signed (signature skipped, not verified)
  std::uint32_t garbage_bytes = 0;  ///< bytes discarded outside accepted frames
  std::uint32_t crc_errors = 0;     ///< complete frame of a known id whose checksum did not match
  std::uint32_t bad_length =
      0;  ///< known id, length above its full length (v1: not its base length)
  std::uint32_t unknown_msgid = 0;       ///< header names an id outside the catalogue
  std::uint32_t bad_incompat_flags = 0;  ///< incompat flags other than "signed"
};

/// Byte-at-a-time MAVLink v1/v2 parser with one fixed frame buffer.
///
/// A candidate frame starts at a magic byte; when it turns out bad (unknown id, bad length, bad
/// CRC) only its magic byte is discarded and the buffered bytes are scanned again for the next
/// magic, so a frame hidden behind garbage or a truncated frame is still found. Because of that
/// rescan the buffer can hold a second complete frame once one is returned: drain it with poll().
///
///   for (const Frame* f = parser.push(byte); f != nullptr; f = parser.poll()) handle(*f);
class Parser {
 public:
  /// Adds one byte; returns the frame it completed, or nullptr. Valid until the next call.
  const Frame* push(std::uint8_t byte);

  /// Returns a further complete frame already in the buffer, or nullptr.
  const Frame* poll();

  /// Pushes every byte of `bytes` and calls on_frame(const Frame&) for each frame completed.
  template <class OnFrame>
  void push(std::span<const std::uint8_t> bytes, OnFrame&& on_frame) {
    for (std::uint8_t b : bytes) {
      for (const Frame* f = push(b); f != nullptr; f = poll()) on_frame(*f);
    }
  }

  const ParserStats& stats() const { return stats_; }

  /// Bytes held for a frame not decided yet: stats().bytes is always the accepted frames' bytes
  /// plus garbage_bytes plus this.
  std::size_t buffered() const { return n_; }

  /// Forgets any partial frame (e.g. after a link reconnect); the statistics stay.
  void reset() {
    n_ = 0;
    expected_ = 0;
  }

 private:
  enum class Verdict : std::uint8_t { NeedMore, Reject, Accept };
  Verdict examine(std::size_t& frame_length);
  void discard(std::size_t count);
  void discard_to_next_magic();
  void take_frame(std::size_t frame_length);

  std::array<std::uint8_t, kMaxFrameLength> buf_{};
  std::size_t n_ = 0;
  std::size_t expected_ =
      0;  ///< length of the buffered candidate once its header checked out, else 0
  Frame frame_{};
  ParserStats stats_{};
};

}  // namespace fc::mavlink
