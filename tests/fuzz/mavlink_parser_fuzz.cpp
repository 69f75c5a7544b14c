// SPDX-License-Identifier: MIT
// libFuzzer target: the MAVLink parser (shared/mavlink/parser.hpp) against a reference parser
// written here from the protocol, not from shared/mavlink. For every input it checks:
//   - the same frames (id, sequence, sender, version, signing, payload) and the same reject counts;
//   - byte accounting: after every byte, bytes = frame bytes + garbage + still buffered, and after
//     a frame's worth of zeros nothing is left buffered;
//   - split-input equivalence: the input fed in two pieces (at a point the input chooses), or byte
//     by byte, gives the same frames and statistics as fed whole;
//   - every accepted frame re-encodes (encode_frame) to a frame the parser reads back identically.
// Input layout: byte 0 holds flags (bit 0: write the right CRC into every candidate frame first, so
// that mutations reach the payloads instead of dying at the checksum), bytes 1-2 the split point,
// the rest is the byte stream.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/message_catalog.hpp"
#include "shared/mavlink/parser.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "mavlink_parser_fuzz: %s\n", what);
    std::abort();
  }
}

// ---- The reference: MAVLink v1/v2 framing as the protocol defines it ------------------------

/// A message the HIL link carries: MAVLink common.xml's id, CRC_EXTRA, length of the v1 fields,
/// and length with the v2 extension fields.
struct RefMessage {
  std::uint32_t id;
  std::uint8_t crc_extra;
  std::size_t base_length;
  std::size_t length;
};

constexpr std::array<RefMessage, 26> kRefMessages{{
    {0, 50, 9, 9},       // HEARTBEAT
    {1, 124, 31, 31},    // SYS_STATUS (the extended sensor fields are not read)
    {20, 214, 20, 20},   // PARAM_REQUEST_READ
    {21, 159, 2, 2},     // PARAM_REQUEST_LIST
    {22, 220, 25, 25},   // PARAM_VALUE
    {23, 168, 23, 23},   // PARAM_SET
    {30, 39, 28, 28},    // ATTITUDE
    {33, 104, 28, 28},   // GLOBAL_POSITION_INT
    {40, 230, 4, 5},     // MISSION_REQUEST (+ mission_type)
    {43, 132, 2, 3},     // MISSION_REQUEST_LIST (+ mission_type)
    {44, 221, 4, 9},     // MISSION_COUNT (+ mission_type, opaque_id)
    {45, 232, 2, 3},     // MISSION_CLEAR_ALL (+ mission_type)
    {47, 153, 3, 8},     // MISSION_ACK (+ mission_type, opaque_id)
    {51, 196, 4, 5},     // MISSION_REQUEST_INT (+ mission_type)
    {65, 118, 42, 42},   // RC_CHANNELS
    {73, 38, 37, 38},    // MISSION_ITEM_INT (+ mission_type)
    {74, 20, 20, 20},    // VFR_HUD
    {76, 152, 33, 33},   // COMMAND_LONG
    {77, 143, 3, 10},    // COMMAND_ACK (+ progress, result_param2, target_system/component)
    {92, 54, 33, 33},    // HIL_RC_INPUTS_RAW
    {93, 47, 81, 81},    // HIL_ACTUATOR_CONTROLS
    {107, 108, 64, 65},  // HIL_SENSOR (+ id)
    {113, 124, 36, 39},  // HIL_GPS (+ id, yaw)
    {115, 4, 64, 64},    // HIL_STATE_QUATERNION
    {251, 170, 18, 18},  // NAMED_VALUE_FLOAT
    {253, 83, 51, 54},   // STATUSTEXT (+ id, chunk_seq)
}};

const RefMessage* ref_message(std::uint32_t id) {
  for (const RefMessage& m : kRefMessages) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

/// CRC-16/MCRF4XX bit by bit: reflected polynomial 0x8408, initial value 0xFFFF.
std::uint16_t ref_crc(std::span<const std::uint8_t> bytes, std::uint8_t crc_extra) {
  std::uint16_t crc = 0xFFFF;
  auto add = [&crc](std::uint8_t b) {
    crc = static_cast<std::uint16_t>(crc ^ b);
    for (int bit = 0; bit < 8; ++bit) {
      crc = static_cast<std::uint16_t>((crc & 1U) != 0 ? (crc >> 1) ^ 0x8408U : crc >> 1);
    }
  };
  for (std::uint8_t b : bytes) add(b);
  add(crc_extra);
  return crc;
}

struct RefFrame {
  std::uint32_t msgid = 0;
  std::uint8_t seq = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  int version = 0;
  bool is_signed = false;
  Bytes payload;  ///< as on the wire
  std::size_t wire_length = 0;
};

struct RefCounts {
  std::size_t garbage = 0;
  std::size_t crc_errors = 0;
  std::size_t bad_length = 0;
  std::size_t unknown_msgid = 0;
  std::size_t bad_incompat_flags = 0;
};

enum class Candidate { Frame, Incomplete, BadFlags, UnknownId, BadLength, BadCrc };

/// What starts at data[i] (a magic byte), judged with every byte the stream has after it.
/// `wire_length` is set once the header names a known message of a valid length.
Candidate judge(std::span<const std::uint8_t> data, std::size_t i, std::size_t& wire_length,
                const RefMessage*& msg) {
  const bool v2 = data[i] == 0xFD;
  const std::size_t left = data.size() - i;
  const std::size_t header = v2 ? 10 : 6;
  if (v2 && left >= 3 && (data[i + 2] & 0xFEU) != 0) return Candidate::BadFlags;
  if (left < header) return Candidate::Incomplete;
  const std::size_t len = data[i + 1];
  const std::uint32_t id =
      v2 ? (data[i + 7] | (data[i + 8] << 8U) | (data[i + 9] << 16U)) : data[i + 5];
  msg = ref_message(id);
  if (msg == nullptr) return Candidate::UnknownId;
  if (v2 ? len > msg->length : len != msg->base_length) return Candidate::BadLength;
  const bool is_signed = v2 && (data[i + 2] & 1U) != 0;
  wire_length = header + len + 2 + (is_signed ? 13 : 0);
  if (left < wire_length) return Candidate::Incomplete;
  const std::uint16_t wire =
      static_cast<std::uint16_t>(data[i + header + len] | (data[i + header + len + 1] << 8U));
  if (wire != ref_crc(data.subspan(i + 1, header - 1 + len), msg->crc_extra))
    return Candidate::BadCrc;
  return Candidate::Frame;
}

struct RefResult {
  std::vector<RefFrame> frames;
  RefCounts counts;
  std::size_t pending = 0;  ///< bytes of an undecided candidate at the end of the stream
};

/// Scans the whole stream: a byte that is not a magic is garbage; a rejected candidate loses only
/// its magic byte and the scan goes on from the next byte; a frame is taken whole.
RefResult ref_parse(std::span<const std::uint8_t> data) {
  RefResult r;
  std::size_t i = 0;
  while (i < data.size()) {
    if (data[i] != 0xFD && data[i] != 0xFE) {
      ++r.counts.garbage;
      ++i;
      continue;
    }
    std::size_t wire_length = 0;
    const RefMessage* msg = nullptr;
    switch (judge(data, i, wire_length, msg)) {
      case Candidate::Incomplete:
        r.pending = data.size() - i;
        return r;
      case Candidate::Frame: {
        const bool v2 = data[i] == 0xFD;
        RefFrame f;
        f.version = v2 ? 2 : 1;
        f.is_signed = v2 && (data[i + 2] & 1U) != 0;
        f.seq = data[i + (v2 ? 4 : 2)];
        f.system_id = data[i + (v2 ? 5 : 3)];
        f.component_id = data[i + (v2 ? 6 : 4)];
        f.msgid = msg->id;
        const std::size_t header = v2 ? 10 : 6;
        f.payload.assign(data.begin() + static_cast<std::ptrdiff_t>(i + header),
                         data.begin() + static_cast<std::ptrdiff_t>(i + header + data[i + 1]));
        f.wire_length = wire_length;
        r.frames.push_back(f);
        i += wire_length;
        continue;
      }
      case Candidate::BadFlags:
        ++r.counts.bad_incompat_flags;
        break;
      case Candidate::UnknownId:
        ++r.counts.unknown_msgid;
        break;
      case Candidate::BadLength:
        ++r.counts.bad_length;
        break;
      case Candidate::BadCrc:
        ++r.counts.crc_errors;
        break;
    }
    ++r.counts.garbage;
    ++i;
  }
  return r;
}

/// Writes the right checksum into every candidate that has a known id, a valid length and all its
/// bytes, left to right, skipping over each frame it completes.
void repair_checksums(Bytes& data) {
  std::size_t i = 0;
  while (i < data.size()) {
    std::size_t wire_length = 0;
    const RefMessage* msg = nullptr;
    if (data[i] == 0xFD || data[i] == 0xFE) {
      const Candidate c = judge(data, i, wire_length, msg);
      if (c == Candidate::BadCrc || c == Candidate::Frame) {
        const std::size_t header = data[i] == 0xFD ? 10 : 6;
        const std::size_t len = data[i + 1];
        const std::uint16_t crc = ref_crc(
            std::span<const std::uint8_t>(data).subspan(i + 1, header - 1 + len), msg->crc_extra);
        data[i + header + len] = static_cast<std::uint8_t>(crc & 0xFFU);
        data[i + header + len + 1] = static_cast<std::uint8_t>(crc >> 8U);
        i += wire_length;
        continue;
      }
    }
    ++i;
  }
}

// ---- The parser under test -------------------------------------------------------------------

struct Run {
  fc::mavlink::Parser parser;
  std::vector<fc::mavlink::Frame> frames;
  std::size_t frame_bytes = 0;

  void take(const fc::mavlink::Frame& f) {
    frames.push_back(f);
    frame_bytes += (f.version == 2 ? 10U : 6U) + f.payload_length + 2U + (f.is_signed ? 13U : 0U);
  }
  void push_whole(std::span<const std::uint8_t> bytes) {
    parser.push(bytes, [this](const fc::mavlink::Frame& f) { take(f); });
  }
  /// Byte by byte, checking the accounting after every byte.
  void push_bytewise(std::span<const std::uint8_t> bytes) {
    for (std::uint8_t b : bytes) {
      for (const fc::mavlink::Frame* f = parser.push(b); f != nullptr; f = parser.poll()) take(*f);
      check_accounting();
    }
  }
  void check_accounting() const {
    const fc::mavlink::ParserStats& s = parser.stats();
    check(s.bytes == frame_bytes + s.garbage_bytes + parser.buffered(),
          "bytes != frames + garbage + buffered");
    check(parser.buffered() < fc::mavlink::kMaxFrameLength, "more than a frame buffered");
    check(s.frames == frames.size(), "frame count differs from the frames returned");
  }
};

bool same_frame(const fc::mavlink::Frame& a, const fc::mavlink::Frame& b) {
  return a.msgid == b.msgid && a.seq == b.seq && a.source.system_id == b.source.system_id &&
         a.source.component_id == b.source.component_id && a.version == b.version &&
         a.is_signed == b.is_signed && a.payload_length == b.payload_length &&
         a.payload == b.payload;
}

bool same_stats(const fc::mavlink::ParserStats& a, const fc::mavlink::ParserStats& b) {
  return a.bytes == b.bytes && a.frames == b.frames && a.frames_v1 == b.frames_v1 &&
         a.frames_signed == b.frames_signed && a.garbage_bytes == b.garbage_bytes &&
         a.crc_errors == b.crc_errors && a.bad_length == b.bad_length &&
         a.unknown_msgid == b.unknown_msgid && a.bad_incompat_flags == b.bad_incompat_flags;
}

void check_same_runs(const Run& a, const Run& b, const char* what) {
  check(a.frames.size() == b.frames.size(), what);
  for (std::size_t k = 0; k < a.frames.size(); ++k)
    check(same_frame(a.frames[k], b.frames[k]), what);
  check(same_stats(a.parser.stats(), b.parser.stats()), what);
  check(a.parser.buffered() == b.parser.buffered(), what);
}

void check_against_reference(const Run& run, const RefResult& ref) {
  check(run.frames.size() == ref.frames.size(), "frame count differs from the reference");
  std::size_t v1 = 0;
  std::size_t signed_frames = 0;
  for (std::size_t k = 0; k < ref.frames.size(); ++k) {
    const fc::mavlink::Frame& f = run.frames[k];
    const RefFrame& r = ref.frames[k];
    check(f.msgid == r.msgid && f.seq == r.seq && f.source.system_id == r.system_id &&
              f.source.component_id == r.component_id && f.version == r.version &&
              f.is_signed == r.is_signed,
          "frame header differs from the reference");
    check(f.payload_length == r.payload.size(), "payload length differs from the reference");
    for (std::size_t b = 0; b < f.payload.size(); ++b) {
      check(f.payload[b] == (b < r.payload.size() ? r.payload[b] : 0),
            "payload differs from the reference");
    }
    v1 += r.version == 1 ? 1 : 0;
    signed_frames += r.is_signed ? 1 : 0;
  }
  const fc::mavlink::ParserStats& s = run.parser.stats();
  check(s.garbage_bytes == ref.counts.garbage, "garbage differs from the reference");
  check(run.parser.buffered() == ref.pending, "buffered bytes differ from the reference");
  check(s.frames_v1 == v1 && s.frames_signed == signed_frames,
        "v1/signed counts differ from the reference");
  check(s.crc_errors == ref.counts.crc_errors, "CRC errors differ from the reference");
  check(s.bad_length == ref.counts.bad_length, "bad lengths differ from the reference");
  check(s.unknown_msgid == ref.counts.unknown_msgid, "unknown ids differ from the reference");
  check(s.bad_incompat_flags == ref.counts.bad_incompat_flags,
        "bad incompat flags differ from the reference");
}

/// Each accepted frame encoded again (v2, unsigned) reads back as the same message.
void check_reencoding(const fc::mavlink::Frame& f) {
  const RefMessage* msg = ref_message(f.msgid);
  check(msg != nullptr, "accepted a frame of an unknown id");
  std::array<std::uint8_t, fc::mavlink::kMaxFrameLength> out{};
  const std::size_t n = fc::mavlink::encode_frame(
      f.msgid, msg->crc_extra, std::span<const std::uint8_t>(f.payload.data(), f.payload_length),
      f.seq, f.source, out);
  check(n > 0, "encode_frame refused an accepted payload");
  Run again;
  again.push_whole(std::span<const std::uint8_t>(out.data(), n));
  check(again.frames.size() == 1 && again.parser.stats().garbage_bytes == 0,
        "re-encoded frame not read back");
  const fc::mavlink::Frame& g = again.frames[0];
  check(g.msgid == f.msgid && g.seq == f.seq && g.source.system_id == f.source.system_id &&
            g.source.component_id == f.source.component_id && g.payload == f.payload,
        "re-encoded frame reads back differently");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // The codec's catalogue must be exactly the reference's message list.
  check(fc::mavlink::kMessageCatalog.size() == kRefMessages.size(),
        "catalogue size differs from the reference");
  for (const RefMessage& m : kRefMessages) {
    const fc::mavlink::MessageInfo* info = fc::mavlink::find_message(m.id);
    check(info != nullptr && info->crc_extra == m.crc_extra && info->base_length == m.base_length &&
              info->length == m.length,
          "catalogue entry differs from the reference");
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  Bytes stream(data + 3, data + size);
  if ((data[0] & 1U) != 0) repair_checksums(stream);
  const std::size_t split =
      (static_cast<std::size_t>(data[1]) | (static_cast<std::size_t>(data[2]) << 8U)) %
      (stream.size() + 1);
  const std::span<const std::uint8_t> all(stream);

  Run whole;
  whole.push_whole(all);
  whole.check_accounting();
  check_against_reference(whole, ref_parse(all));

  Run pieces;
  pieces.push_whole(all.first(split));
  pieces.push_whole(all.subspan(split));
  check_same_runs(whole, pieces, "two pieces differ from the whole input");

  Run bytewise;
  bytewise.push_bytewise(all);
  check_same_runs(whole, bytewise, "byte by byte differs from the whole input");

  for (const fc::mavlink::Frame& f : whole.frames) check_reencoding(f);

  // A frame's worth of zeros decides every candidate: nothing is left buffered, and the reference
  // over the same bytes agrees.
  const Bytes zeros(fc::mavlink::kMaxFrameLength, 0);
  whole.push_whole(zeros);
  whole.check_accounting();
  check(whole.parser.buffered() == 0, "bytes still buffered after a frame's worth of zeros");
  stream.insert(stream.end(), zeros.begin(), zeros.end());
  check_against_reference(whole, ref_parse(stream));
  return 0;
}
