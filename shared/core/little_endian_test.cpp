// SPDX-License-Identifier: MIT
#include "shared/core/little_endian.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <span>

namespace {

namespace le = fc::little_endian;

// Usable in constant expressions: the codecs prove their message sizes with static_assert.
constexpr std::array<std::uint8_t, 4> stored_u32() {
  std::array<std::uint8_t, 4> b{};
  le::store(b, std::uint32_t{0x12345678U});
  return b;
}
static_assert(stored_u32() == std::array<std::uint8_t, 4>{0x78, 0x56, 0x34, 0x12});
static_assert(le::load<std::uint32_t>(std::array<std::uint8_t, 4>{0x78, 0x56, 0x34, 0x12}) ==
              0x12345678U);

TEST(LittleEndian, StoresLeastSignificantByteFirst) {
  std::array<std::uint8_t, 8> b{};
  EXPECT_EQ(le::store(b, std::uint16_t{0xBEEF}), 2U);
  EXPECT_EQ(b[0], 0xEF);
  EXPECT_EQ(b[1], 0xBE);
  EXPECT_EQ(b[2], 0x00);

  EXPECT_EQ(le::store(b, std::uint64_t{0x0102030405060708ULL}), 8U);
  EXPECT_EQ(b, (std::array<std::uint8_t, 8>{8, 7, 6, 5, 4, 3, 2, 1}));
}

TEST(LittleEndian, SignedIntegersAreTwosComplement) {
  std::array<std::uint8_t, 4> b{};
  le::store(b, std::int32_t{-2});
  EXPECT_EQ(b, (std::array<std::uint8_t, 4>{0xFE, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(le::load<std::int32_t>(b), -2);

  le::store(b, std::int8_t{-128});
  EXPECT_EQ(b[0], 0x80);
  EXPECT_EQ(le::load<std::int8_t>(b), -128);
  EXPECT_EQ(le::load<std::int16_t>(std::array<std::uint8_t, 2>{0x00, 0x80}),
            std::numeric_limits<std::int16_t>::min());
}

TEST(LittleEndian, FloatsAreIeee754) {
  std::array<std::uint8_t, 8> b{};
  EXPECT_EQ(le::store(b, 1.0F), 4U);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x00);
  EXPECT_EQ(b[2], 0x80);
  EXPECT_EQ(b[3], 0x3F);  // 0x3F800000
  EXPECT_EQ(le::load<float>(b), 1.0F);

  EXPECT_EQ(le::store(b, -2.5), 8U);
  EXPECT_EQ(b, (std::array<std::uint8_t, 8>{0, 0, 0, 0, 0, 0, 0x04, 0xC0}));  // 0xC004000000000000
  EXPECT_EQ(le::load<double>(b), -2.5);
}

TEST(LittleEndian, RoundTripsExtremes) {
  std::array<std::uint8_t, 8> b{};
  le::store(b, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(le::load<std::uint64_t>(b), std::numeric_limits<std::uint64_t>::max());
  le::store(b, std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(le::load<std::int64_t>(b), std::numeric_limits<std::int64_t>::min());
  le::store(b, std::numeric_limits<float>::lowest());
  EXPECT_EQ(le::load<float>(b), std::numeric_limits<float>::lowest());
}

TEST(LittleEndian, ShortBuffersAreBounded) {
  // A store writes only what fits, a load reads missing bytes as zero.
  std::array<std::uint8_t, 3> b{0xAA, 0xAA, 0xAA};
  EXPECT_EQ(le::store(std::span<std::uint8_t>(b).subspan(1), std::uint32_t{0x11223344U}), 2U);
  EXPECT_EQ(b, (std::array<std::uint8_t, 3>{0xAA, 0x44, 0x33}));
  EXPECT_EQ(le::store(std::span<std::uint8_t>{}, std::uint16_t{0xFFFF}), 0U);

  EXPECT_EQ(le::load<std::uint32_t>(std::array<std::uint8_t, 2>{0x44, 0x33}), 0x3344U);
  EXPECT_EQ(le::load<std::uint32_t>(std::span<const std::uint8_t>{}), 0U);
}

}  // namespace
