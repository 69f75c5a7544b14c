// SPDX-License-Identifier: MIT
// The ULog file sink: bytes reach the file; a failed write stops the writer (the sink returns
// false) and close() reports it with the file's name.
#include "sim/io/ulog_file_sink.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

TEST(UlogFileSink, AppendsEveryByte) {
  const fs::path p = fs::path(testing::TempDir()) / "sink_ok.ulg";
  sim::io::UlogFileSink file{p};
  const fc::ulog::ByteSink sink = file.sink();
  const std::array<std::uint8_t, 3> a{'U', 'L', 'o'};
  const std::vector<std::uint8_t> b(70000, 0x5A);  // more than stdio buffers at once
  EXPECT_TRUE(sink(a));
  EXPECT_TRUE(sink(b));
  file.close();
  std::ifstream in(p, std::ios::binary);
  const std::vector<char> got((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
  ASSERT_EQ(got.size(), a.size() + b.size());
  EXPECT_EQ(got[0], 'U');
  EXPECT_EQ(got[2], 'o');
  EXPECT_EQ(static_cast<unsigned char>(got.back()), 0x5AU);
}

TEST(UlogFileSink, AFullDiskRefusesBytesAndCloseNamesTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  sim::io::UlogFileSink file{"/dev/full"};
  const fc::ulog::ByteSink sink = file.sink();
  const std::vector<std::uint8_t> big(1U << 20, 1);  // past any buffer: the write itself fails
  EXPECT_FALSE(sink(big));
  EXPECT_FALSE(sink(big));  // stays failed
  std::string error;
  try {
    file.close();
  } catch (const sim::io::OutputError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("/dev/full"), std::string::npos) << error;
}

}  // namespace
