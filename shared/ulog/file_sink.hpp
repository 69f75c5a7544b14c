// SPDX-License-Identifier: MIT
#pragma once
// Host only: a ByteSink that appends to a file through stdio. Not part of fc_ulog (shared code does
// no I/O); the simulator and the interop tools include it. Atomic publication (write to a temporary
// name, then rename) is the caller's business.
#include <cstdio>
#include <span>
#include <string>

#include "shared/ulog/byte_sink.hpp"

namespace fc::ulog {

class FileSink {
 public:
  FileSink() = default;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;
  ~FileSink() { close(); }

  /// Creates or truncates `path`; false if it cannot be opened.
  bool open(const std::string& path) {
    close();
    file_ = std::fopen(path.c_str(), "wb");
    ok_ = file_ != nullptr;
    return ok_;
  }

  /// Flushes and closes; false if any write or the close failed.
  bool close() {
    if (file_ == nullptr) return ok_;
    ok_ = (std::fclose(file_) == 0) && ok_;
    file_ = nullptr;
    return ok_;
  }

  bool ok() const { return ok_; }

  ByteSink sink() { return ByteSink{this, &FileSink::append}; }

 private:
  static bool append(void* self, std::span<const std::uint8_t> bytes) {
    auto* s = static_cast<FileSink*>(self);
    if (s->file_ == nullptr ||
        std::fwrite(bytes.data(), 1, bytes.size(), s->file_) != bytes.size()) {
      s->ok_ = false;
    }
    return s->ok_;
  }

  std::FILE* file_ = nullptr;
  bool ok_ = true;
};

}  // namespace fc::ulog
