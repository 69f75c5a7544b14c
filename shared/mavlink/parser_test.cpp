// SPDX-License-Identifier: MIT
// The parser must survive anything a serial line can deliver: every case counts what it rejected,
// recovers the good frames around it, and accounts for every byte it was given.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "shared/mavlink/crc_x25.hpp"
#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/mav_enums.hpp"
#include "shared/mavlink/message_catalog.hpp"
#include "shared/mavlink/parser.hpp"

namespace fc::mavlink {
namespace {

using Bytes = std::vector<std::uint8_t>;

template <Message M>
Bytes frame_of(const M& m, FrameEncoder& enc) {
  std::array<std::uint8_t, kMaxFrameLength> out{};
  const std::size_t n = enc.encode(m, out);
  return Bytes(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n));
}

HilSensor sensor(std::uint64_t t) {
  HilSensor s;
  s.time_usec = t;
  s.xacc = 0.5F;
  s.zacc = -9.75F;
  s.fields_updated = kHilSensorAllFields;
  return s;
}

/// Feeds bytes, collects accepted frames, and checks the byte accounting.
struct Harness {
  Parser parser;
  std::vector<Frame> frames;
  std::uint64_t accepted_bytes = 0;

  void feed(const Bytes& bytes) {
    parser.push(bytes, [this](const Frame& f) {
      frames.push_back(f);
      accepted_bytes += (f.version == 2 ? kHeaderLengthV2 : kHeaderLengthV1) + f.payload_length +
                        kChecksumLength + (f.is_signed ? kSignatureLength : 0);
    });
  }
  /// bytes = accepted + discarded + still buffered (at most one frame's worth).
  void expect_accounting() const {
    const ParserStats& s = parser.stats();
    EXPECT_EQ(accepted_bytes + s.garbage_bytes + parser.buffered(), s.bytes);
    EXPECT_LT(parser.buffered(), kMaxFrameLength);
    EXPECT_EQ(s.frames, frames.size());
  }
};

TEST(Parser, FramesBehindGarbageAreFound) {
  FrameEncoder enc{LinkAddress{1, 1}};
  Harness h;
  h.feed({0x00, 0x55, 0xAA, 0x13});
  h.feed(frame_of(sensor(1000), enc));
  h.feed({0x01, 0x02});
  h.feed(frame_of(sensor(2000), enc));
  ASSERT_EQ(h.frames.size(), 2U);
  EXPECT_EQ(decode<HilSensor>(h.frames[0])->time_usec, 1000U);
  EXPECT_EQ(decode<HilSensor>(h.frames[1])->time_usec, 2000U);
  EXPECT_EQ(h.parser.stats().garbage_bytes, 6U);
  h.expect_accounting();
}

TEST(Parser, BadCrcIsCountedAndNextFrameRecovered) {
  FrameEncoder enc{LinkAddress{1, 1}};
  Bytes bad = frame_of(sensor(1), enc);
  bad[12] ^= 0x40;  // flip a payload bit
  Harness h;
  h.feed(bad);
  h.feed(frame_of(sensor(2), enc));
  ASSERT_EQ(h.frames.size(), 1U);
  EXPECT_EQ(decode<HilSensor>(h.frames[0])->time_usec, 2U);
  EXPECT_EQ(h.parser.stats().crc_errors, 1U);
  h.expect_accounting();
}

TEST(Parser, TruncatedFrameDoesNotSwallowTheNextOne) {
  FrameEncoder enc{LinkAddress{1, 1}};
  Bytes cut = frame_of(sensor(1), enc);
  cut.resize(cut.size() / 2);  // the link dropped the second half
  Harness h;
  h.feed(cut);
  h.feed(frame_of(sensor(2), enc));
  h.feed(frame_of(sensor(3), enc));
  ASSERT_EQ(h.frames.size(), 2U);
  EXPECT_EQ(decode<HilSensor>(h.frames[0])->time_usec, 2U);
  EXPECT_EQ(decode<HilSensor>(h.frames[1])->time_usec, 3U);
  EXPECT_GE(h.parser.stats().crc_errors, 1U);
  h.expect_accounting();
}

TEST(Parser, UnknownIdAndBadLengthAreCounted) {
  FrameEncoder enc{LinkAddress{1, 1}};
  Bytes unknown = frame_of(Heartbeat{}, enc);
  unknown[7] = 0x02;  // msgid 2 (SYSTEM_TIME) is not in our catalogue
  Bytes too_long = frame_of(Heartbeat{}, enc);
  too_long[1] = 10;  // HEARTBEAT is at most 9 bytes
  too_long.push_back(0x00);
  Harness h;
  h.feed(unknown);
  h.feed(too_long);
  h.feed(frame_of(Heartbeat{}, enc));
  ASSERT_EQ(h.frames.size(), 1U);
  EXPECT_EQ(h.parser.stats().unknown_msgid, 1U);
  EXPECT_EQ(h.parser.stats().bad_length, 1U);
  h.expect_accounting();
}

TEST(Parser, V1WithWrongLengthIsRejected) {
  // v1 carries exactly the base fields; a 10-byte v1 HEARTBEAT is malformed.
  Harness h;
  h.feed({0xFE, 10, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(h.parser.stats().bad_length, 1U);
  EXPECT_TRUE(h.frames.empty());
}

TEST(Parser, SignedFrameSignatureIsSkipped) {
  FrameEncoder enc{LinkAddress{1, 1}};
  Bytes f = frame_of(sensor(7), enc);
  // Setting the signed flag changes the CRC input: recompute it as a signing sender would.
  f[2] = kIncompatSigned;
  const std::size_t len = f[1];
  CrcX25 crc;
  crc.add(std::span<const std::uint8_t>(f.data() + 1, kHeaderLengthV2 - 1 + len));
  crc.add(HilSensor::kCrcExtra);
  f[kHeaderLengthV2 + len] = static_cast<std::uint8_t>(crc.value());
  f[kHeaderLengthV2 + len + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
  for (int i = 0; i < 13; ++i) f.push_back(static_cast<std::uint8_t>(0xFD));  // signature of magics
  Harness h;
  h.feed(f);
  h.feed(frame_of(sensor(8), enc));
  ASSERT_EQ(h.frames.size(), 2U);
  EXPECT_TRUE(h.frames[0].is_signed);
  EXPECT_EQ(decode<HilSensor>(h.frames[0])->time_usec, 7U);
  EXPECT_EQ(decode<HilSensor>(h.frames[1])->time_usec, 8U);
  EXPECT_EQ(h.parser.stats().frames_signed, 1U);
  EXPECT_EQ(h.parser.stats().garbage_bytes, 0U);
}

TEST(Parser, UnsupportedIncompatFlagsAreRejected) {
  FrameEncoder enc{LinkAddress{1, 1}};
  Bytes f = frame_of(sensor(7), enc);
  f[2] = 0x02;
  Harness h;
  h.feed(f);
  EXPECT_TRUE(h.frames.empty());
  EXPECT_EQ(h.parser.stats().bad_incompat_flags, 1U);
}

TEST(ParserFuzz, RandomBytesNeverCrashAndAreAllAccounted) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  Harness h;
  Bytes noise(200000);
  for (auto& b : noise) {
    // Bias towards magic bytes so many candidate frames are tried.
    const int r = byte(rng);
    b = r < 16 ? kMagicV2 : (r < 24 ? kMagicV1 : static_cast<std::uint8_t>(byte(rng)));
  }
  h.feed(noise);
  h.expect_accounting();
  EXPECT_EQ(h.parser.stats().bytes, noise.size());
  EXPECT_GT(
      h.parser.stats().unknown_msgid + h.parser.stats().bad_length + h.parser.stats().crc_errors,
      1000U);
}

TEST(ParserFuzz, MutatedFramesAmongGoodOnesLoseOnlyTheMutated) {
  std::mt19937 rng(777);
  FrameEncoder enc{LinkAddress{1, 1}};
  Harness h;
  std::vector<std::uint64_t> sent_good;
  for (std::uint64_t i = 0; i < 3000; ++i) {
    Bytes f = frame_of(sensor(i), enc);
    const int kind = static_cast<int>(rng() % 6);
    if (kind == 0) {
      f[rng() % f.size()] ^= static_cast<std::uint8_t>(1U << (rng() % 8));  // one bit error
    } else if (kind == 1) {
      f.resize(rng() % f.size());  // truncated
    } else if (kind == 2) {
      // garbage (no magic bytes, so it cannot start a frame) before the good frame
      Bytes g(rng() % 40);
      for (auto& b : g) b = static_cast<std::uint8_t>(rng() % 0xFD);
      h.feed(g);
      sent_good.push_back(i);
    } else {
      sent_good.push_back(i);
    }
    h.feed(f);
  }
  h.expect_accounting();
  // Every unmutated frame arrives, in order, and no mutated one does: a one-bit error is always
  // caught by the CRC (or by the magic/length checks), and a truncated frame never completes.
  std::vector<std::uint64_t> got;
  for (const Frame& f : h.frames) {
    const auto s = decode<HilSensor>(f);
    ASSERT_TRUE(s.has_value());
    got.push_back(s->time_usec);
  }
  EXPECT_EQ(got, sent_good);
}

TEST(ParserFuzz, HeavyCorruptionNeverYieldsAFrameThatWasNotSent) {
  // Bursts of bit flips, inserted and deleted bytes over a v1/v2 mix: whatever comes out must be a
  // frame that was sent, intact (same seq and time), and the parser must keep finding clean ones.
  std::mt19937 rng(4242);
  FrameEncoder enc{LinkAddress{3, 4}};
  Harness h;
  std::vector<std::uint64_t> clean_sent;
  for (std::uint64_t i = 0; i < 5000; ++i) {
    Bytes f = frame_of(sensor(i), enc);
    if (i % 7 == 0) {
      // The same message as a hand-made v1 frame (base fields only, no trimming).
      Bytes v1{kMagicV1, static_cast<std::uint8_t>(HilSensor::kBaseLength), f[4], 3,
               4,        static_cast<std::uint8_t>(HilSensor::kId)};
      std::array<std::uint8_t, HilSensor::kLength> p{};
      PayloadWriter w{p};
      encode_payload(sensor(i), w);
      v1.insert(v1.end(), p.begin(), p.begin() + HilSensor::kBaseLength);
      CrcX25 crc;
      crc.add(std::span<const std::uint8_t>(v1.data() + 1, v1.size() - 1));
      crc.add(HilSensor::kCrcExtra);
      v1.push_back(static_cast<std::uint8_t>(crc.value()));
      v1.push_back(static_cast<std::uint8_t>(crc.value() >> 8));
      f = v1;
    }
    if (rng() % 2 == 0) {
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !f.empty(); ++e) {
        const std::size_t at = rng() % f.size();
        switch (rng() % 3) {
          case 0:
            f[at] ^= static_cast<std::uint8_t>(1U + rng() % 255);
            break;
          case 1:
            f.insert(f.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(rng()));
            break;
          default:
            f.erase(f.begin() + static_cast<std::ptrdiff_t>(at));
            break;
        }
      }
    } else {
      clean_sent.push_back(i);
    }
    h.feed(f);
  }
  h.expect_accounting();
  std::vector<std::uint64_t> received;
  for (const Frame& f : h.frames) {
    const auto s = decode<HilSensor>(f);
    ASSERT_TRUE(s.has_value());
    const HilSensor want = sensor(s->time_usec);
    EXPECT_LT(s->time_usec, 5000U);
    EXPECT_EQ(f.seq, static_cast<std::uint8_t>(s->time_usec));
    EXPECT_EQ(s->xacc, want.xacc);
    EXPECT_EQ(s->zacc, want.zacc);
    EXPECT_EQ(s->fields_updated, want.fields_updated);
    received.push_back(s->time_usec);
  }
  // A damaged frame may swallow the start of the clean one after it, but the rescan gives those
  // bytes back, so every clean frame arrives (a damaged one may too, if the edit was undone by
  // luck).
  for (std::uint64_t t : clean_sent) {
    EXPECT_TRUE(std::find(received.begin(), received.end(), t) != received.end())
        << "lost clean frame " << t;
  }
  EXPECT_GT(h.parser.stats().frames_v1, 300U);
}

}  // namespace
}  // namespace fc::mavlink
