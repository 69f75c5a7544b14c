// SPDX-License-Identifier: MIT
#include "shared/estimation/ring_buffer.hpp"

#include <gtest/gtest.h>

namespace {

TEST(RingBuffer, FirstInFirstOut) {
  fc::RingBuffer<int, 4> b;
  EXPECT_TRUE(b.empty());
  for (int k = 1; k <= 3; ++k) EXPECT_TRUE(b.push(k));
  EXPECT_EQ(b.size(), 3U);
  EXPECT_EQ(b.oldest(), 1);
  EXPECT_EQ(b.newest(), 3);
  EXPECT_EQ(b.at(1), 2);
  b.pop();
  EXPECT_EQ(b.oldest(), 2);
  EXPECT_EQ(b.size(), 2U);
}

TEST(RingBuffer, FullBufferDropsTheOldest) {
  fc::RingBuffer<int, 3> b;
  for (int k = 1; k <= 3; ++k) b.push(k);
  EXPECT_TRUE(b.full());
  EXPECT_FALSE(b.push(4));  // 1 dropped
  EXPECT_EQ(b.size(), 3U);
  EXPECT_EQ(b.oldest(), 2);
  EXPECT_EQ(b.newest(), 4);
  // Wrapping many times keeps the order.
  for (int k = 5; k < 100; ++k) b.push(k);
  EXPECT_EQ(b.at(0), 97);
  EXPECT_EQ(b.at(1), 98);
  EXPECT_EQ(b.at(2), 99);
  b.clear();
  EXPECT_TRUE(b.empty());
}

}  // namespace
