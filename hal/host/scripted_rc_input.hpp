// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "hal/rc_input.hpp"

namespace hal::host {

/// RC input driven by a scenario: sticks centred, throttle low, and the failure switch (1-based
/// channel `switch_channel`, the flight application's FW_AF_RC_CHAN) high inside the scenario's
/// [on, off) windows. Eight channels, or as many as reach the switch.
class ScriptedRcInput {
 public:
  struct Window {
    std::uint64_t on_us = 0;
    std::uint64_t off_us = 0;
  };
  static constexpr std::uint16_t kLowUs = 1000;
  static constexpr std::uint16_t kHighUs = 2000;

  /// FW_AF_RC_CHAN's default.
  static constexpr std::size_t kDefaultSwitchChannel = 8;

  /// A channel outside 1..RcFrame::kMaxChannels sends no switch at all.
  explicit ScriptedRcInput(std::span<const Window> windows,
                           std::size_t switch_channel = kDefaultSwitchChannel)
      : windows_(windows.begin(), windows.end()), channel_(switch_channel) {}

  /// Produces the frame for time now_us (called once per control tick).
  void update(std::uint64_t now_us) {
    frame_.time_us = now_us;
    const bool sends_switch = channel_ >= 1 && channel_ <= hal::RcFrame::kMaxChannels;
    frame_.channel_count = static_cast<std::uint8_t>(sends_switch && channel_ > 8 ? channel_ : 8);
    frame_.pulse_us.fill(0);
    for (std::size_t i = 0; i < frame_.channel_count; ++i) frame_.pulse_us[i] = 1500;
    frame_.pulse_us[2] = kLowUs;  // throttle stick (AETR order) low
    bool on = false;
    for (const Window& w : windows_) on = on || (now_us >= w.on_us && now_us < w.off_us);
    if (sends_switch) frame_.pulse_us[channel_ - 1U] = on ? kHighUs : kLowUs;
    switch_on_ = on;
    valid_ = true;
  }
  bool latest(hal::RcFrame& out) {
    if (!valid_) return false;
    out = frame_;
    return true;
  }
  bool switch_on() const { return switch_on_; }

 private:
  std::vector<Window> windows_;
  std::size_t channel_;
  hal::RcFrame frame_{};
  bool valid_ = false;
  bool switch_on_ = false;
};
static_assert(hal::RcInput<ScriptedRcInput>);

}  // namespace hal::host
