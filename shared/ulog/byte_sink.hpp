// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>

namespace fc::ulog {

/// Where a log's bytes go (a file on the host, an SD-card queue or a RAM buffer on target).
/// A function pointer and its context rather than a virtual interface: no RTTI, no heap, and the
/// writer compiles once for every kind of sink.
struct ByteSink {
  void* context = nullptr;
  /// Appends all of `bytes`; returns false if it could not (disk full, queue full).
  bool (*append)(void* context, std::span<const std::uint8_t> bytes) = nullptr;

  bool valid() const { return append != nullptr; }
  bool operator()(std::span<const std::uint8_t> bytes) const { return append(context, bytes); }
};

}  // namespace fc::ulog
