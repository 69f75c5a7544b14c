// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fc {

enum class LossChange : std::uint8_t { None, Lost, Regained };

/// Loss of a periodic input (the HIL state on the board's clock): lost once nothing arrived for
/// longer than the bound after a first arrival (before it, nothing was lost: the source has not
/// started). Reports each entry and exit once. Integer us, no clock reads.
class LossMonitor {
 public:
  explicit constexpr LossMonitor(std::uint32_t timeout_us) : timeout_us_(timeout_us) {}

  constexpr void arrived(std::uint64_t t_us) {
    seen_ = true;
    last_us_ = t_us;
  }

  /// The decision at `now_us`: Lost on the update the loss starts, Regained on the first update
  /// after an arrival ended it.
  constexpr LossChange update(std::uint64_t now_us) {
    const bool lost = seen_ && now_us > last_us_ && now_us - last_us_ > timeout_us_;
    if (lost == lost_) return LossChange::None;
    lost_ = lost;
    return lost ? LossChange::Lost : LossChange::Regained;
  }

  constexpr bool lost() const { return lost_; }
  constexpr bool seen() const { return seen_; }
  constexpr std::uint64_t last_us() const { return last_us_; }

 private:
  std::uint32_t timeout_us_;
  std::uint64_t last_us_ = 0;
  bool seen_ = false;
  bool lost_ = false;
};

}  // namespace fc
