// SPDX-License-Identifier: MIT
#pragma once
// The mission protocol with integer positions (QGroundControl and PX4 v1.10).
#include <array>
#include <cstddef>
#include <cstdint>

#include "shared/mavlink/message.hpp"

namespace fc::mavlink {

/// MISSION_REQUEST (#40): the float form of MISSION_REQUEST_INT (answered with ITEM_INT).
struct MissionRequest {
  static constexpr std::uint32_t kId = 40;
  static constexpr std::uint8_t kCrcExtra = 230;
  static constexpr std::size_t kBaseLength = 4;
  static constexpr std::size_t kLength = 5;

  std::uint16_t seq = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  ///< extension: MAV_MISSION_TYPE

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.seq, m.target_system, m.target_component, m.mission_type);
  }
};
static_assert(Message<MissionRequest> &&
              encoded_length<MissionRequest>() == MissionRequest::kLength);

/// MISSION_REQUEST_LIST (#43): starts a download.
struct MissionRequestList {
  static constexpr std::uint32_t kId = 43;
  static constexpr std::uint8_t kCrcExtra = 132;
  static constexpr std::size_t kBaseLength = 2;
  static constexpr std::size_t kLength = 3;

  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  ///< extension: MAV_MISSION_TYPE

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.target_system, m.target_component, m.mission_type);
  }
};
static_assert(Message<MissionRequestList> &&
              encoded_length<MissionRequestList>() == MissionRequestList::kLength);

/// MISSION_COUNT (#44): starts an upload, or answers a download request.
struct MissionCount {
  static constexpr std::uint32_t kId = 44;
  static constexpr std::uint8_t kCrcExtra = 221;
  static constexpr std::size_t kBaseLength = 4;
  static constexpr std::size_t kLength = 9;

  std::uint16_t count = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  ///< extension: MAV_MISSION_TYPE
  std::uint32_t opaque_id = 0;    ///< extension: 0 = none

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.count, m.target_system, m.target_component, m.mission_type, m.opaque_id);
  }
};
static_assert(Message<MissionCount> && encoded_length<MissionCount>() == MissionCount::kLength);

/// MISSION_CLEAR_ALL (#45).
struct MissionClearAll {
  static constexpr std::uint32_t kId = 45;
  static constexpr std::uint8_t kCrcExtra = 232;
  static constexpr std::size_t kBaseLength = 2;
  static constexpr std::size_t kLength = 3;

  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  ///< extension: MAV_MISSION_TYPE

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.target_system, m.target_component, m.mission_type);
  }
};
static_assert(Message<MissionClearAll> &&
              encoded_length<MissionClearAll>() == MissionClearAll::kLength);

/// MISSION_ACK (#47): the end of a transfer, with MAV_MISSION_RESULT.
struct MissionAck {
  static constexpr std::uint32_t kId = 47;
  static constexpr std::uint8_t kCrcExtra = 153;
  static constexpr std::size_t kBaseLength = 3;
  static constexpr std::size_t kLength = 8;

  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t type = 0;          ///< MAV_MISSION_RESULT
  std::uint8_t mission_type = 0;  ///< extension: MAV_MISSION_TYPE
  std::uint32_t opaque_id = 0;    ///< extension: 0 = none

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.target_system, m.target_component, m.type, m.mission_type, m.opaque_id);
  }
};
static_assert(Message<MissionAck> && encoded_length<MissionAck>() == MissionAck::kLength);

/// MISSION_REQUEST_INT (#51): asks for item `seq`.
struct MissionRequestInt {
  static constexpr std::uint32_t kId = 51;
  static constexpr std::uint8_t kCrcExtra = 196;
  static constexpr std::size_t kBaseLength = 4;
  static constexpr std::size_t kLength = 5;

  std::uint16_t seq = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t mission_type = 0;  ///< extension: MAV_MISSION_TYPE

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.seq, m.target_system, m.target_component, m.mission_type);
  }
};
static_assert(Message<MissionRequestInt> &&
              encoded_length<MissionRequestInt>() == MissionRequestInt::kLength);

/// MISSION_ITEM_INT (#73): one item; x, y degE7 (or local), z m as the frame says.
struct MissionItemInt {
  static constexpr std::uint32_t kId = 73;
  static constexpr std::uint8_t kCrcExtra = 38;
  static constexpr std::size_t kBaseLength = 37;
  static constexpr std::size_t kLength = 38;

  float param1 = 0;
  float param2 = 0;
  float param3 = 0;
  float param4 = 0;
  std::int32_t x = 0;  ///< latitude, degE7
  std::int32_t y = 0;  ///< longitude, degE7
  float z = 0;         ///< altitude, m (frame)
  std::uint16_t seq = 0;
  std::uint16_t command = 0;  ///< MAV_CMD
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t frame = 0;  ///< MAV_FRAME
  std::uint8_t current = 0;
  std::uint8_t autocontinue = 0;
  std::uint8_t mission_type = 0;  ///< extension: MAV_MISSION_TYPE

  /// The fields in wire order, for encoding and decoding alike (message.hpp).
  static constexpr void fields(auto& m, auto& io) {
    io(m.param1, m.param2, m.param3, m.param4, m.x, m.y, m.z, m.seq, m.command, m.target_system,
       m.target_component, m.frame, m.current, m.autocontinue, m.mission_type);
  }
};
static_assert(Message<MissionItemInt> &&
              encoded_length<MissionItemInt>() == MissionItemInt::kLength);

}  // namespace fc::mavlink
