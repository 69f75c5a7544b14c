// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "hal/rc_input.hpp"

namespace hal::host {

/// RC input driven by a scenario: sticks centred, throttle low, and the failure switch on
/// channel 8 (index 7, or another) high inside the scenario's [on, off) windows.
class ScriptedRcInput {
 public:
  struct Window {
    std::uint64_t on_us = 0;
    std::uint64_t off_us = 0;
  };
  static constexpr std::uint16_t kLowUs = 1000;
  static constexpr std::uint16_t kHighUs = 2000;

  explicit ScriptedRcInput(std::span<const Window> windows, std::size_t switch_channel = 7)
      : windows_(windows.begin(), windows.end()), channel_(switch_channel) {}

  /// Produces the frame for time now_us (called once per control tick).
  void update(std::uint64_t now_us) {
    frame_.time_us = now_us;
    frame_.channel_count = 8;
    frame_.pulse_us.fill(0);
    for (std::size_t i = 0; i < frame_.channel_count; ++i) frame_.pulse_us[i] = 1500;
    frame_.pulse_us[2] = kLowUs;  // throttle stick (AETR order) low
    bool on = false;
    for (const Window& w : windows_) on = on || (now_us >= w.on_us && now_us < w.off_us);
    if (channel_ < hal::RcFrame::kMaxChannels) frame_.pulse_us[channel_] = on ? kHighUs : kLowUs;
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
