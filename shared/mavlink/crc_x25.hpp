// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace fc::mavlink {

/// CRC-16/MCRF4XX ("X.25" in MAVLink's checksum.h): poly 0x1021 reflected, init 0xFFFF, no final
/// xor.
class CrcX25 {
 public:
  static constexpr std::uint16_t kInit = 0xFFFF;

  constexpr void add(std::uint8_t b) {
    std::uint8_t t = static_cast<std::uint8_t>(b ^ static_cast<std::uint8_t>(crc_ & 0xFFU));
    t = static_cast<std::uint8_t>(t ^ static_cast<std::uint8_t>(t << 4));
    crc_ = static_cast<std::uint16_t>((crc_ >> 8) ^ (static_cast<unsigned>(t) << 8) ^
                                      (static_cast<unsigned>(t) << 3) ^
                                      (static_cast<unsigned>(t) >> 4));
  }

  constexpr void add(std::span<const std::uint8_t> bytes) {
    for (std::uint8_t b : bytes) add(b);
  }

  constexpr std::uint16_t value() const { return crc_; }

 private:
  std::uint16_t crc_ = kInit;
};

// The catalogue check value of CRC-16/MCRF4XX over "123456789" is 0x6F91.
static_assert([] {
  CrcX25 c;
  for (char ch : {'1', '2', '3', '4', '5', '6', '7', '8', '9'})
    c.add(static_cast<std::uint8_t>(ch));
  return c.value() == 0x6F91;
}());

}  // namespace fc::mavlink
