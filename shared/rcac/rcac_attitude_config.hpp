// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/rcac/rcac_axis.hpp"
#include "shared/rcac/rcac_channel_config.hpp"

namespace fc {

/// One channel of the attitude augmentation: RCAC hyper-parameters, mixing and switch.
struct RcacChannelSettings {
  RcacChannelConfig<float> rcac{};
  float alpha = 1.0F;   ///< rate channels: out = alpha * PID + u; angle channels: not used
  bool enabled = true;  ///< per-channel switch (..._SW)
};

/// The five channels plus the global switch (FW_RCAC_EN). Built by load_rcac_config().
struct RcacAttitudeConfig {
  bool enabled = false;
  std::array<RcacChannelSettings, kRcacAxisCount> channel{};
};

}  // namespace fc
