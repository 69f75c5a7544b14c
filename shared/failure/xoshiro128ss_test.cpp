// SPDX-License-Identifier: MIT
#include "shared/failure/xoshiro128ss.hpp"

#include <gtest/gtest.h>

#include "shared/failure/split_mix64.hpp"

namespace {

TEST(SplitMix64, PublishedReferenceOutputsForSeedZero) {
  // Outputs of Vigna's splitmix64.c for state 0 (widely published test vector).
  fc::SplitMix64 sm(0);
  EXPECT_EQ(sm.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(sm.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(sm.next(), 0x06C45D188009454FULL);
}

TEST(Xoshiro128ss, FirstOutputsFromStateOneTwoThreeFourByHand) {
  // By hand from the algorithm: s = (1,2,3,4): rotl(2*5, 7)*9 = 1280*9 = 11520; the state becomes
  // (7, 0, 1026, 12288) so the next is 0; then (12295, 1029, 1029, 25165824): rotl(5145,7)*9.
  fc::Xoshiro128ss r(std::array<std::uint32_t, 4>{1, 2, 3, 4});
  EXPECT_EQ(r.next(), 11520U);
  const std::array<std::uint32_t, 4> after1{7, 0, 1026, 12288};
  EXPECT_EQ(r.state(), after1);
  EXPECT_EQ(r.next(), 0U);
  const std::array<std::uint32_t, 4> after2{12295, 1029, 1029, 25165824};
  EXPECT_EQ(r.state(), after2);
  EXPECT_EQ(r.next(), 5145U * 128U * 9U);
}

TEST(Xoshiro128ss, SeedingSplitsTwoSplitMixOutputsLowWordFirst) {
  fc::Xoshiro128ss r(0);
  const std::array<std::uint32_t, 4> expected{0x7B1DCDAFU, 0xE220A839U, 0xA1B965F4U, 0x6E789E6AU};
  EXPECT_EQ(r.state(), expected);
}

TEST(Xoshiro128ss, ReseedRestartsTheSequenceAndSeedsDiffer) {
  fc::Xoshiro128ss a(42);
  fc::Xoshiro128ss b(43);
  const std::uint32_t a0 = a.next();
  const std::uint32_t a1 = a.next();
  EXPECT_NE(a0, b.next());
  a.reseed(42);
  EXPECT_EQ(a.next(), a0);
  EXPECT_EQ(a.next(), a1);
}

// The generator is usable at compile time, so the same bits are a language guarantee.
static_assert(fc::Xoshiro128ss(std::array<std::uint32_t, 4>{1, 2, 3, 4}).next() == 11520U);

}  // namespace
