// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "shared/ulog/byte_sink.hpp"
#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// Syslog levels, as ULog's 'L' message uses them.
enum class LogLevel : std::uint8_t {
  Emergency = 0,
  Alert,
  Critical,
  Error,
  Warning,
  Notice,
  Info,
  Debug
};

enum class WriteError : std::uint8_t {
  None,
  NoSink,               ///< the sink has no append function
  NotStarted,           ///< write_header() has not been called
  AlreadyStarted,       ///< write_header() called twice
  DefinitionsClosed,    ///< a definition ('F', 'I', 'P') after the first subscription or data
  BadName,              ///< a key or topic name that is not an identifier
  BadFormat,            ///< a format string format_payload_size() rejects
  DuplicateFormat,      ///< a second format for the same message name
  TooLong,              ///< the message would exceed ULog's 65535-byte message size
  TooMany,              ///< more formats or subscriptions than the fixed tables hold
  UnknownFormat,        ///< a subscription to a message name with no format
  UnknownSubscription,  ///< data for a msg_id that was never subscribed
  WrongSize,            ///< data whose size differs from its format's
  SinkFailed,           ///< the sink refused bytes; the log is truncated and the writer stops
};

std::string_view to_string(WriteError e);

struct WriterStats {
  std::uint32_t messages = 0;       ///< messages written, file header excluded
  std::uint64_t bytes = 0;          ///< bytes handed to the sink
  std::uint32_t rejected = 0;       ///< calls refused for bad input or order (nothing written)
  std::uint32_t sink_failures = 0;  ///< 0 or 1: after a failure the writer refuses everything
};

/// Writes PX4's ULog format (version 1) into a byte sink, with no heap and no buffering.
///
/// Order, as the format requires: write_header(); then definitions (formats, info, parameters);
/// then the data section (subscriptions, data, log text, sync), where definitions are refused.
/// A refused call writes nothing and returns why; a sink failure stops the writer for good (a
/// message cut in the middle makes the rest of the file unreadable, so writing on is pointless).
class UlogWriter {
 public:
  static constexpr std::size_t kMaxFormats = 24;
  static constexpr std::size_t kMaxSubscriptions = 32;
  static constexpr std::size_t kMaxKeyLength = 255;  ///< 'I'/'P' key length is one byte

  explicit UlogWriter(ByteSink sink) : sink_(sink) {}

  /// File header (magic, version 1, start time) and the flag-bits message.
  WriteError write_header(std::uint64_t start_timestamp_us);

  /// 'F': "name:type field;...;" (basic types only; first field "uint64_t timestamp").
  WriteError write_format(std::string_view format);
  template <Topic T>
  WriteError write_format() {
    return write_format(T::kFormat);
  }

  /// 'I' information, e.g. ("sys_name", "fwfail") is logged with key "char[6] sys_name".
  WriteError write_info_string(std::string_view name, std::string_view value);
  WriteError write_info_int32(std::string_view name, std::int32_t value);
  WriteError write_info_uint32(std::string_view name, std::uint32_t value);

  /// 'P' parameters (PX4 names, e.g. "FW_RR_P").
  WriteError write_parameter_float(std::string_view name, float value);
  WriteError write_parameter_int32(std::string_view name, std::int32_t value);

  /// 'A': subscribes one instance (multi_id) of a topic whose format was written; on success
  /// `msg_id` is the id to pass to write_data().
  WriteError add_subscription(std::string_view topic_name, std::uint8_t multi_id,
                              std::uint16_t& msg_id);
  template <Topic T>
  WriteError add_subscription(std::uint8_t multi_id, std::uint16_t& msg_id) {
    return add_subscription(T::kName, multi_id, msg_id);
  }

  /// 'D': one sample, exactly its format's size.
  WriteError write_data(std::uint16_t msg_id, std::span<const std::uint8_t> payload);
  template <Topic T>
  WriteError write(std::uint16_t msg_id, const T& sample) {
    std::array<std::uint8_t, T::kSize> buf{};
    FieldWriter w{buf};
    sample.serialize(w);
    return write_data(msg_id, buf);
  }

  /// 'L': a text message, e.g. a failure transition.
  WriteError write_log(LogLevel level, std::uint64_t timestamp_us, std::string_view text);

  /// 'S': sync marker, lets a reader recover after a corrupt region.
  WriteError write_sync();

  const WriterStats& stats() const { return stats_; }
  bool failed() const { return phase_ == Phase::Failed; }

 private:
  enum class Phase : std::uint8_t { Empty, Definitions, Data, Failed };
  struct FormatEntry {
    std::uint32_t name_hash = 0;
    std::uint16_t size = 0;
  };

  WriteError write_keyed(char type, std::string_view key_type, std::string_view name,
                         std::span<const std::uint8_t> value);
  WriteError check_started();
  WriteError check_definitions_open();
  WriteError reject(WriteError e);
  /// Message header (size, type) and up to three parts, as one ULog message.
  WriteError emit(char type, std::span<const std::uint8_t> a, std::span<const std::uint8_t> b = {},
                  std::span<const std::uint8_t> c = {});
  bool append(std::span<const std::uint8_t> bytes);

  ByteSink sink_;
  Phase phase_ = Phase::Empty;
  std::array<FormatEntry, kMaxFormats> formats_{};
  std::size_t format_count_ = 0;
  std::array<std::uint16_t, kMaxSubscriptions> subscription_size_{};
  std::size_t subscription_count_ = 0;
  WriterStats stats_{};
};

}  // namespace fc::ulog
