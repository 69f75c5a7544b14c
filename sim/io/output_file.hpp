// SPDX-License-Identifier: MIT
#pragma once
// Writing output files with every write and the close checked: a full disk, a quota, /dev/full
// or an I/O error is an OutputError naming the file, never a short file and exit status 0.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sim::io {

/// A failed output: "FILE: cannot write: No space left on device".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file written in pieces. The first failure throws; close() must be called to learn whether
/// the last bytes reached the file (the destructor closes too, but cannot report).
class OutputFile {
 public:
  /// Creates or truncates `path`. Throws OutputError.
  explicit OutputFile(const std::filesystem::path& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(std::string_view bytes);
  void write(std::span<const std::uint8_t> bytes);
  /// Flushes and closes. Throws OutputError; after a failed write it throws that failure again.
  void close();
  const std::filesystem::path& path() const { return path_; }
  std::uint64_t bytes_written() const { return bytes_; }

 private:
  [[noreturn]] void fail(const char* what, int error);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
  std::string failed_;  ///< the first failure's message
};

/// Creates or truncates `path` with `bytes`. Throws OutputError.
void write_file(const std::filesystem::path& path, std::string_view bytes);
void write_file(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

/// Writes `bytes` to a temporary beside `path` (PATH.tmp<pid>) and renames it over `path`, so a
/// reader sees the old file or the whole new one; the temporary is removed on any failure. A
/// `path` that exists and is not a regular file (a device such as /dev/full, a FIFO) is written
/// in place: renaming over it would replace the device. Throws OutputError.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace sim::io
