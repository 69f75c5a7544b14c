// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "shared/control/mixer_config.hpp"
#include "shared/core/actuator.hpp"
#include "shared/core/control_demand.hpp"

namespace fc {

/// Roll, pitch, yaw, throttle -> AIL_L, AIL_R, ELE, THR, RUD (normalised, before the failure
/// injector). PX4 simple-mixer semantics per output (see MixerOutput).
class Mixer {
 public:
  Mixer() = default;
  explicit Mixer(const MixerConfig& c) : config_(c) {}

  void configure(const MixerConfig& c) { config_ = c; }
  const MixerConfig& config() const { return config_; }

  /// Surfaces in [-1, 1] (or tighter per-output limits), THR in [0, 1]. A non-finite input drives
  /// its outputs to their offset (trim), clamped, and is counted.
  ActuatorCommands mix(const ControlDemand& demand);

  std::uint32_t nonfinite_inputs() const { return nonfinite_inputs_; }

 private:
  MixerConfig config_{};
  std::uint32_t nonfinite_inputs_ = 0;
};

}  // namespace fc
