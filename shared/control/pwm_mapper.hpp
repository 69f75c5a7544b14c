// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/control/mixer_config.hpp"
#include "shared/core/actuator.hpp"

namespace fc {

/// Pulse widths for FMU AUX1..8, us (index 0 = AUX1).
struct PwmFrame {
  std::array<std::uint16_t, kAuxChannels> pulse_us{};
};

/// Physical actuator commands (after the failure injector) -> AUX PWM pulses. See PwmConfig.
class PwmMapper {
 public:
  PwmMapper() = default;
  explicit PwmMapper(const PwmConfig& c) : config_(c) {}

  void configure(const PwmConfig& c) { config_ = c; }
  const PwmConfig& config() const { return config_; }

  PwmFrame map(const ActuatorCommands& commands, bool armed);

  /// Pulses with every channel disarmed (boot, failsafe).
  PwmFrame disarmed() const;

  std::uint32_t nonfinite_commands() const { return nonfinite_commands_; }

 private:
  PwmConfig config_{};
  std::uint32_t nonfinite_commands_ = 0;
};

}  // namespace fc
