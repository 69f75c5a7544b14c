// SPDX-License-Identifier: MIT
#include "hal/stm32f7/ring_buffer.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

TEST(RingBuffer, FifoOrderAndCapacity) {
  hal::RingBuffer<4> r;
  EXPECT_TRUE(r.empty());
  for (std::uint8_t b = 1; b <= 4; ++b) EXPECT_TRUE(r.push(b));
  EXPECT_FALSE(r.push(5)) << "a full ring refuses, never overwrites";
  EXPECT_EQ(r.size(), 4U);
  std::uint8_t out = 0;
  for (std::uint8_t b = 1; b <= 4; ++b) {
    ASSERT_TRUE(r.pop(out));
    EXPECT_EQ(out, b);
  }
  EXPECT_FALSE(r.pop(out));
}

TEST(RingBuffer, IndicesWrapPastTheCapacityManyTimes) {
  hal::RingBuffer<8> r;
  std::uint8_t next_in = 0;
  std::uint8_t next_out = 0;
  // 1000 rounds of 3 in, 3 out: the indices pass the capacity (and 2^8) many times over.
  for (int round = 0; round < 1000; ++round) {
    for (int i = 0; i < 3; ++i) ASSERT_TRUE(r.push(next_in++));
    for (int i = 0; i < 3; ++i) {
      std::uint8_t b = 0;
      ASSERT_TRUE(r.pop(b));
      ASSERT_EQ(b, next_out++);
    }
  }
  EXPECT_TRUE(r.empty());
}

}  // namespace
