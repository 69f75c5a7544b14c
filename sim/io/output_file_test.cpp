// SPDX-License-Identifier: MIT
// Every write and close checked: /dev/full (ENOSPC on the first flush) is an error naming the file.
#include "sim/io/output_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const sim::io::OutputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(OutputFile, WritesAndCloses) {
  const fs::path p = fs::path(testing::TempDir()) / "out_ok.txt";
  sim::io::OutputFile f(p);
  f.write(std::string_view("abc"));
  f.write(std::string(100000, 'x'));
  f.close();
  EXPECT_EQ(read(p).size(), 100003U);
  EXPECT_EQ(f.bytes_written(), 100003U);
  fs::remove(p);
}

TEST(OutputFile, DevFullIsAnErrorAtTheWriteOrTheClose) {
  // A small write sits in the stdio buffer: the failure comes at the close.
  sim::io::OutputFile small("/dev/full");
  small.write(std::string_view("a,b\n"));
  EXPECT_EQ(error_of([&] { small.close(); }), "/dev/full: cannot write: No space left on device");
  // A large one fails at the write itself, and the close repeats the failure.
  sim::io::OutputFile big("/dev/full");
  EXPECT_EQ(error_of([&] { big.write(std::string(1 << 20, 'x')); }),
            "/dev/full: cannot write: No space left on device");
  EXPECT_EQ(error_of([&] { big.close(); }), "/dev/full: cannot write: No space left on device");
  EXPECT_EQ(error_of([] { sim::io::write_file("/dev/full", std::string_view("x")); }),
            "/dev/full: cannot write: No space left on device");
  EXPECT_EQ(error_of([] { sim::io::write_file("/nonexistent/dir/f", std::string_view("x")); }),
            "/nonexistent/dir/f: cannot open for writing: No such file or directory");
}

TEST(OutputFile, AtomicWriteReplacesWholeAndNeverADevice) {
  const fs::path p = fs::path(testing::TempDir()) / "atomic.json";
  sim::io::write_file_atomically(p, "old");
  sim::io::write_file_atomically(p, "new");
  EXPECT_EQ(read(p), "new");
  // /dev/full is written in place (and fails): renaming a temporary over it would replace the
  // device node when run as root.
  EXPECT_EQ(error_of([] { sim::io::write_file_atomically("/dev/full", "x"); }),
            "/dev/full: cannot write: No space left on device");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_FALSE(fs::exists("/dev/full.tmp" + std::to_string(::getpid())));
  EXPECT_EQ(error_of([] { sim::io::write_file_atomically(testing::TempDir(), "x"); }),
            fs::path(testing::TempDir()).string() + ": is a directory");
  for (const auto& e : fs::directory_iterator(testing::TempDir())) {
    EXPECT_EQ(e.path().string().find("atomic.json.tmp"), std::string::npos)
        << "temporary left: " << e.path();
  }
  fs::remove(p);
}

}  // namespace
