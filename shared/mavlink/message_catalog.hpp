// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

#include "shared/mavlink/command_ack.hpp"
#include "shared/mavlink/command_long.hpp"
#include "shared/mavlink/heartbeat.hpp"
#include "shared/mavlink/hil_actuator_controls.hpp"
#include "shared/mavlink/hil_gps.hpp"
#include "shared/mavlink/hil_rc_inputs_raw.hpp"
#include "shared/mavlink/hil_sensor.hpp"
#include "shared/mavlink/hil_state_quaternion.hpp"
#include "shared/mavlink/mission_protocol.hpp"
#include "shared/mavlink/named_value_float.hpp"
#include "shared/mavlink/param_protocol.hpp"
#include "shared/mavlink/rc_channels.hpp"
#include "shared/mavlink/statustext.hpp"
#include "shared/mavlink/telemetry.hpp"

namespace fc::mavlink {

/// What the parser needs to check a frame of a message id it knows.
struct MessageInfo {
  std::uint32_t id = 0;
  std::uint8_t crc_extra = 0;
  std::uint8_t base_length = 0;  ///< v1 payload length (no extensions)
  std::uint8_t length = 0;       ///< full v2 payload length (with extensions)
};

template <Message M>
constexpr MessageInfo info_of() {
  return {M::kId, M::kCrcExtra, static_cast<std::uint8_t>(M::kBaseLength),
          static_cast<std::uint8_t>(M::kLength)};
}

/// Every message this codec knows, sorted by id.
inline constexpr std::array<MessageInfo, 26> kMessageCatalog{
    info_of<Heartbeat>(),
    info_of<SysStatus>(),
    info_of<ParamRequestRead>(),
    info_of<ParamRequestList>(),
    info_of<ParamValue>(),
    info_of<ParamSet>(),
    info_of<Attitude>(),
    info_of<GlobalPositionInt>(),
    info_of<MissionRequest>(),
    info_of<MissionRequestList>(),
    info_of<MissionCount>(),
    info_of<MissionClearAll>(),
    info_of<MissionAck>(),
    info_of<MissionRequestInt>(),
    info_of<RcChannels>(),
    info_of<MissionItemInt>(),
    info_of<VfrHud>(),
    info_of<CommandLong>(),
    info_of<CommandAck>(),
    info_of<HilRcInputsRaw>(),
    info_of<HilActuatorControls>(),
    info_of<HilSensor>(),
    info_of<HilGps>(),
    info_of<HilStateQuaternion>(),
    info_of<NamedValueFloat>(),
    info_of<Statustext>(),
};

static_assert(
    [] {
      for (std::size_t i = 1; i < kMessageCatalog.size(); ++i) {
        if (kMessageCatalog[i - 1].id >= kMessageCatalog[i].id) return false;
      }
      for (const MessageInfo& m : kMessageCatalog) {
        if (m.base_length == 0 || m.base_length > m.length) return false;
      }
      return true;
    }(),
    "catalogue must be sorted by id, unique, with 0 < base length <= length");

/// The catalogue entry for an id, or nullptr if the id is unknown.
constexpr const MessageInfo* find_message(std::uint32_t id) {
  for (const MessageInfo& m : kMessageCatalog) {
    if (m.id == id) return &m;
    if (m.id > id) break;
  }
  return nullptr;
}

}  // namespace fc::mavlink
