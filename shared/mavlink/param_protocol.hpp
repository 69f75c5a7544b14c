// SPDX-License-Identifier: MIT
#pragma once
// The parameter protocol (PARAM_REQUEST_READ, PARAM_REQUEST_LIST, PARAM_VALUE, PARAM_SET).
#include <array>
#include <cstddef>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// PARAM_REQUEST_READ (#20): one parameter by name, or by index when index >= 0.
struct ParamRequestRead {
  static constexpr std::uint32_t kId = 20;
  static constexpr std::uint8_t kCrcExtra = 214;
  static constexpr std::size_t kBaseLength = 20;
  static constexpr std::size_t kLength = 20;

  std::int16_t param_index = -1;  ///< -1: by name
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::array<char, 16> param_id{};

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.param_index, m.target_system, m.target_component, m.param_id);
  }
};
static_assert(Message<ParamRequestRead> &&
              encoded_length<ParamRequestRead>() == ParamRequestRead::kLength);

/// PARAM_REQUEST_LIST (#21): every parameter, as PARAM_VALUEs.
struct ParamRequestList {
  static constexpr std::uint32_t kId = 21;
  static constexpr std::uint8_t kCrcExtra = 159;
  static constexpr std::size_t kBaseLength = 2;
  static constexpr std::size_t kLength = 2;

  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) { io(m.target_system, m.target_component); }
};
static_assert(Message<ParamRequestList> &&
              encoded_length<ParamRequestList>() == ParamRequestList::kLength);

/// PARAM_VALUE (#22): one parameter (value as MAV_PARAM_TYPE says; int32 bytewise).
struct ParamValue {
  static constexpr std::uint32_t kId = 22;
  static constexpr std::uint8_t kCrcExtra = 220;
  static constexpr std::size_t kBaseLength = 25;
  static constexpr std::size_t kLength = 25;

  float param_value = 0;
  std::uint16_t param_count = 0;
  std::uint16_t param_index = 0;
  std::array<char, 16> param_id{};
  std::uint8_t param_type = 0;  ///< MAV_PARAM_TYPE

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.param_value, m.param_count, m.param_index, m.param_id, m.param_type);
  }
};
static_assert(Message<ParamValue> && encoded_length<ParamValue>() == ParamValue::kLength);

/// PARAM_SET (#23): a new value; answered with PARAM_VALUE.
struct ParamSet {
  static constexpr std::uint32_t kId = 23;
  static constexpr std::uint8_t kCrcExtra = 168;
  static constexpr std::size_t kBaseLength = 23;
  static constexpr std::size_t kLength = 23;

  float param_value = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::array<char, 16> param_id{};
  std::uint8_t param_type = 0;  ///< MAV_PARAM_TYPE

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.param_value, m.target_system, m.target_component, m.param_id, m.param_type);
  }
};
static_assert(Message<ParamSet> && encoded_length<ParamSet>() == ParamSet::kLength);

}  // namespace fc::mavlink
