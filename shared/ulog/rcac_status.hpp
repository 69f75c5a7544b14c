// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shared/ulog/topic_format.hpp"

namespace fc::ulog {

/// rcac_status: the internals of one RCAC channel (testbed topic). One instance per channel, the
/// channel index being the multi_id, as PX4 logs multiple instances of one topic.
struct RcacStatus {
  static constexpr std::string_view kName = "rcac_status";
  static constexpr std::string_view kFormat =
      "rcac_status:uint64_t timestamp;float z;float u;float[4] rho;float trace_p;uint32_t resets;"
      "uint8_t channel;";
  static constexpr std::size_t kSize = 41;

  std::uint64_t timestamp = 0;  ///< us
  float z = 0;                  ///< performance variable (tracking error)
  float u = 0;                  ///< RCAC output added to the channel
  std::array<float, 4> rho{};   ///< controller coefficients
  float trace_p = 0;            ///< trace of the RLS covariance
  std::uint32_t resets = 0;     ///< covariance resets so far
  std::uint8_t channel =
      0;  ///< fc::RcacAxis: 0 pitch angle, 1 roll angle, 2 pitch rate, 3 roll rate, 4 yaw rate

  constexpr void serialize(FieldWriter& w) const {
    w.u64(timestamp).f32(z).f32(u).f32(rho).f32(trace_p).u32(resets).u8(channel);
  }
};
static_assert(topic_consistent<RcacStatus>());

}  // namespace fc::ulog
