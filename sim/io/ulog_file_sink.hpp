// SPDX-License-Identifier: MIT
#pragma once
// A ULog ByteSink that appends to a file through OutputFile (host only; shared/ does no I/O).
// Atomic publication (write to a temporary name, then rename) is the caller's business.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "shared/ulog/byte_sink.hpp"
#include "sim/io/output_file.hpp"

namespace sim::io {

class UlogFileSink {
 public:
  /// Creates or truncates `path`. Throws OutputError.
  explicit UlogFileSink(const std::filesystem::path& path) : file_(path) {}

  /// The writer's view: a failed write returns false (the writer stops and counts it) instead of
  /// throwing through flight code; close() reports it.
  fc::ulog::ByteSink sink() { return fc::ulog::ByteSink{this, &UlogFileSink::append}; }

  /// Flushes and closes. Throws OutputError naming the file if any write or the close failed.
  void close() {
    if (!failed_.empty()) throw OutputError(failed_);
    file_.close();
  }

 private:
  static bool append(void* self, std::span<const std::uint8_t> bytes) {
    auto* s = static_cast<UlogFileSink*>(self);
    if (!s->failed_.empty()) return false;
    try {
      s->file_.write(bytes);
    } catch (const OutputError& e) {
      s->failed_ = e.what();
      return false;
    }
    return true;
  }

  OutputFile file_;
  std::string failed_;  ///< the first failure's message
};

}  // namespace sim::io
