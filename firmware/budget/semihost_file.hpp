// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace fw {

/// A host file read through ARM semihosting (SYS_OPEN / SYS_READ / SYS_CLOSE): QEMU (or a
/// debugger) serves the calls. Only for the QEMU budget image; a board without a debugger would
/// fault on the breakpoint.
class SemihostFile {
 public:
  SemihostFile() = default;
  SemihostFile(const SemihostFile&) = delete;
  SemihostFile& operator=(const SemihostFile&) = delete;
  ~SemihostFile() { close(); }

  /// Opens `path` (NUL-terminated, `length` characters without the NUL) for binary reading.
  bool open(const char* path, std::size_t length);
  /// Reads exactly out.size() bytes; false on a short read (end of file or error).
  bool read_exact(std::span<std::uint8_t> out);
  void close();
  bool is_open() const { return handle_ >= 0; }

 private:
  std::int32_t handle_ = -1;
};

}  // namespace fw
