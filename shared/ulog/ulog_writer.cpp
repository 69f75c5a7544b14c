// SPDX-License-Identifier: MIT
#include "shared/ulog/ulog_writer.hpp"

#include <bit>

namespace fc::ulog {
namespace {

constexpr std::array<std::uint8_t, 7> kMagic{'U', 'L', 'o', 'g', 0x01, 0x12, 0x35};
constexpr std::uint8_t kVersion = 1;
constexpr std::array<std::uint8_t, 8> kSyncMagic{0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12};
constexpr std::size_t kMaxMessageSize = 0xFFFF;

/// FNV-1a: formats are remembered by name hash, so no name storage is needed.
constexpr std::uint32_t hash_name(std::string_view s) {
  std::uint32_t h = 2166136261U;
  for (char c : s) h = (h ^ static_cast<std::uint8_t>(c)) * 16777619U;
  return h;
}

template <std::size_t N>
constexpr std::array<std::uint8_t, N> le_bytes(std::uint64_t v) {
  std::array<std::uint8_t, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<std::uint8_t>(v >> (8U * i));
  return out;
}

std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

/// Small bounded text builder for 'I'/'P' keys ("char[12] sys_name").
class KeyBuilder {
 public:
  KeyBuilder& text(std::string_view s) {
    for (char c : s) put(c);
    return *this;
  }
  KeyBuilder& number(std::size_t v) {
    std::array<char, 20> digits{};
    std::size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0) put(digits[--n]);
    return *this;
  }
  bool overflowed() const { return overflow_; }
  std::span<const std::uint8_t> bytes() const {
    return {reinterpret_cast<const std::uint8_t*>(buf_.data()), len_};
  }

 private:
  void put(char c) {
    if (len_ < buf_.size()) {
      buf_[len_++] = c;
    } else {
      overflow_ = true;
    }
  }
  std::array<char, UlogWriter::kMaxKeyLength> buf_{};
  std::size_t len_ = 0;
  bool overflow_ = false;
};

}  // namespace

std::string_view to_string(WriteError e) {
  switch (e) {
    case WriteError::None:
      return "ok";
    case WriteError::NoSink:
      return "no sink";
    case WriteError::NotStarted:
      return "header not written yet";
    case WriteError::AlreadyStarted:
      return "header already written";
    case WriteError::DefinitionsClosed:
      return "definition after the data section started";
    case WriteError::BadName:
      return "name is not an identifier";
    case WriteError::BadFormat:
      return "malformed format string";
    case WriteError::DuplicateFormat:
      return "format for this message name already written";
    case WriteError::TooLong:
      return "message longer than 65535 bytes";
    case WriteError::TooMany:
      return "too many formats or subscriptions";
    case WriteError::UnknownFormat:
      return "subscription to a message with no format";
    case WriteError::UnknownSubscription:
      return "data for an unknown msg_id";
    case WriteError::WrongSize:
      return "data size differs from the format";
    case WriteError::SinkFailed:
      return "sink refused bytes";
  }
  return "unknown error";
}

WriteError UlogWriter::reject(WriteError e) {
  if (e != WriteError::SinkFailed) ++stats_.rejected;
  return e;
}

bool UlogWriter::append(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return true;
  if (!sink_(bytes)) {
    phase_ = Phase::Failed;
    ++stats_.sink_failures;
    return false;
  }
  stats_.bytes += bytes.size();
  return true;
}

WriteError UlogWriter::emit(char type, std::span<const std::uint8_t> a,
                            std::span<const std::uint8_t> b, std::span<const std::uint8_t> c) {
  const std::size_t size = a.size() + b.size() + c.size();
  if (size > kMaxMessageSize) return reject(WriteError::TooLong);
  const std::array<std::uint8_t, 3> header{static_cast<std::uint8_t>(size),
                                           static_cast<std::uint8_t>(size >> 8),
                                           static_cast<std::uint8_t>(type)};
  if (!append(header) || !append(a) || !append(b) || !append(c)) return WriteError::SinkFailed;
  ++stats_.messages;
  return WriteError::None;
}

WriteError UlogWriter::write_header(std::uint64_t start_timestamp_us) {
  if (!sink_.valid()) return reject(WriteError::NoSink);
  if (phase_ == Phase::Failed) return WriteError::SinkFailed;
  if (phase_ != Phase::Empty) return reject(WriteError::AlreadyStarted);
  const auto ts = le_bytes<8>(start_timestamp_us);
  if (!append(kMagic) || !append(std::span<const std::uint8_t>(&kVersion, 1)) || !append(ts)) {
    return WriteError::SinkFailed;
  }
  phase_ = Phase::Definitions;
  // Flag bits: no compatible or incompatible features, no appended data (offsets all zero).
  const std::array<std::uint8_t, 40> flags{};
  return emit('B', flags);
}

WriteError UlogWriter::check_started() {
  if (phase_ == Phase::Failed) return WriteError::SinkFailed;
  if (phase_ == Phase::Empty)
    return reject(sink_.valid() ? WriteError::NotStarted : WriteError::NoSink);
  return WriteError::None;
}

WriteError UlogWriter::check_definitions_open() {
  if (const WriteError e = check_started(); e != WriteError::None) return e;
  return phase_ == Phase::Data ? reject(WriteError::DefinitionsClosed) : WriteError::None;
}

WriteError UlogWriter::write_format(std::string_view format) {
  if (const WriteError e = check_definitions_open(); e != WriteError::None) return e;
  const std::size_t size = format_payload_size(format);
  if (size == 0) return reject(WriteError::BadFormat);
  if (size > kMaxMessageSize - 2) return reject(WriteError::TooLong);
  const std::uint32_t h = hash_name(format_name(format));
  for (std::size_t i = 0; i < format_count_; ++i) {
    if (formats_[i].name_hash == h) return reject(WriteError::DuplicateFormat);
  }
  if (format_count_ == formats_.size()) return reject(WriteError::TooMany);
  const WriteError e = emit('F', bytes_of(format));
  if (e == WriteError::None) formats_[format_count_++] = {h, static_cast<std::uint16_t>(size)};
  return e;
}

WriteError UlogWriter::write_keyed(char type, std::string_view key_type, std::string_view name,
                                   std::span<const std::uint8_t> value) {
  if (const WriteError e = check_definitions_open(); e != WriteError::None) return e;
  if (!is_identifier(name)) return reject(WriteError::BadName);
  KeyBuilder key;
  key.text(key_type);
  if (key_type == "char") key.text("[").number(value.size()).text("]");
  key.text(" ").text(name);
  if (key.overflowed()) return reject(WriteError::TooLong);
  const auto key_len = static_cast<std::uint8_t>(key.bytes().size());
  return emit(type, std::span<const std::uint8_t>(&key_len, 1), key.bytes(), value);
}

WriteError UlogWriter::write_info_string(std::string_view name, std::string_view value) {
  return write_keyed('I', "char", name, bytes_of(value));
}

WriteError UlogWriter::write_info_int32(std::string_view name, std::int32_t value) {
  return write_keyed('I', "int32_t", name, le_bytes<4>(static_cast<std::uint32_t>(value)));
}

WriteError UlogWriter::write_info_uint32(std::string_view name, std::uint32_t value) {
  return write_keyed('I', "uint32_t", name, le_bytes<4>(value));
}

WriteError UlogWriter::write_parameter_float(std::string_view name, float value) {
  return write_keyed('P', "float", name, le_bytes<4>(std::bit_cast<std::uint32_t>(value)));
}

WriteError UlogWriter::write_parameter_int32(std::string_view name, std::int32_t value) {
  return write_keyed('P', "int32_t", name, le_bytes<4>(static_cast<std::uint32_t>(value)));
}

WriteError UlogWriter::add_subscription(std::string_view topic_name, std::uint8_t multi_id,
                                        std::uint16_t& msg_id) {
  if (const WriteError e = check_started(); e != WriteError::None) return e;
  if (!is_identifier(topic_name)) return reject(WriteError::BadName);
  const std::uint32_t h = hash_name(topic_name);
  const FormatEntry* format = nullptr;
  for (std::size_t i = 0; i < format_count_; ++i) {
    if (formats_[i].name_hash == h) format = &formats_[i];
  }
  if (format == nullptr) return reject(WriteError::UnknownFormat);
  if (subscription_count_ == subscription_size_.size()) return reject(WriteError::TooMany);
  const auto id = static_cast<std::uint16_t>(subscription_count_);
  const std::array<std::uint8_t, 3> head{multi_id, static_cast<std::uint8_t>(id),
                                         static_cast<std::uint8_t>(id >> 8)};
  const WriteError e = emit('A', head, bytes_of(topic_name));
  if (e == WriteError::None) {
    phase_ = Phase::Data;
    subscription_size_[subscription_count_++] = format->size;
    msg_id = id;
  }
  return e;
}

WriteError UlogWriter::write_data(std::uint16_t msg_id, std::span<const std::uint8_t> payload) {
  if (const WriteError e = check_started(); e != WriteError::None) return e;
  if (msg_id >= subscription_count_) return reject(WriteError::UnknownSubscription);
  if (payload.size() != subscription_size_[msg_id]) return reject(WriteError::WrongSize);
  const auto id = le_bytes<2>(msg_id);
  return emit('D', id, payload);
}

WriteError UlogWriter::write_log(LogLevel level, std::uint64_t timestamp_us,
                                 std::string_view text) {
  if (const WriteError e = check_started(); e != WriteError::None) return e;
  // PX4 writes the level as an ASCII digit ('0' emergency .. '7' debug).
  const std::uint8_t lvl = static_cast<std::uint8_t>('0' + static_cast<std::uint8_t>(level));
  const auto ts = le_bytes<8>(timestamp_us);
  const WriteError e = emit('L', std::span<const std::uint8_t>(&lvl, 1), ts, bytes_of(text));
  if (e == WriteError::None) phase_ = Phase::Data;
  return e;
}

WriteError UlogWriter::write_sync() {
  if (const WriteError e = check_started(); e != WriteError::None) return e;
  const WriteError e = emit('S', kSyncMagic);
  if (e == WriteError::None) phase_ = Phase::Data;
  return e;
}

}  // namespace fc::ulog
