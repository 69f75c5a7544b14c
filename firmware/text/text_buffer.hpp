// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace fw {

/// Fixed-capacity text line for console output without printf (no heap, safe in fault handlers).
/// Appends beyond the capacity are dropped, and `truncated()` says so.
template <std::size_t N>
class TextBuffer {
 public:
  TextBuffer& operator<<(std::string_view s) {
    for (char c : s) put(c);
    return *this;
  }
  TextBuffer& dec(std::uint64_t v) {
    std::array<char, 20> digits{};
    std::size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10U);
      v /= 10U;
    } while (v != 0U);
    while (n > 0) put(digits[--n]);
    return *this;
  }
  TextBuffer& sdec(std::int64_t v) {
    if (v < 0) {
      put('-');
      return dec(static_cast<std::uint64_t>(-(v + 1)) + 1U);
    }
    return dec(static_cast<std::uint64_t>(v));
  }
  TextBuffer& hex(std::uint32_t v) {
    constexpr std::string_view kDigits = "0123456789abcdef";
    *this << "0x";
    for (int shift = 28; shift >= 0; shift -= 4) put(kDigits[(v >> shift) & 0xFU]);
    return *this;
  }
  std::string_view view() const { return {buf_.data(), len_}; }
  bool truncated() const { return truncated_; }
  void clear() {
    len_ = 0;
    truncated_ = false;
  }

 private:
  void put(char c) {
    if (len_ < N) {
      buf_[len_++] = c;
    } else {
      truncated_ = true;
    }
  }
  std::array<char, N> buf_{};
  std::size_t len_ = 0;
  bool truncated_ = false;
};

}  // namespace fw
