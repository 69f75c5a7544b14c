// SPDX-License-Identifier: MIT
#include "firmware/text/text_buffer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace {

TEST(TextBuffer, FormatsDecimalSignedAndHex) {
  fw::TextBuffer<64> t;
  t << "v=";
  t.dec(0) << ",";
  t.dec(1234567890123ULL) << ",";
  t.sdec(-42) << ",";
  t.sdec(std::numeric_limits<std::int64_t>::min()) << ",";
  t.hex(0xC0A5D00DU);
  EXPECT_EQ(t.view(), "v=0,1234567890123,-42,-9223372036854775808,0xc0a5d00d");
  EXPECT_FALSE(t.truncated());
}

TEST(TextBuffer, DropsWhatDoesNotFitAndSaysSo) {
  fw::TextBuffer<5> t;
  t << "abcdefgh";
  EXPECT_EQ(t.view(), "abcde");
  EXPECT_TRUE(t.truncated());
  t.clear();
  EXPECT_EQ(t.view(), "");
  EXPECT_FALSE(t.truncated());
}

}  // namespace
