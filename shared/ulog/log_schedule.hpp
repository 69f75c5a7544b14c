// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/ulog/logged_topic.hpp"

namespace fc::ulog {

/// Which topics a flight log writes on a tick of the lock-stepped clock. A topic's due times are
/// the multiples of its interval from time 0, and it is written on the first tick at or after
/// each: a 50 ms topic on a 4 ms tick is written at 0, 52, 100, 152 ms ..., 20 samples a second
/// as PX4's 50 ms asks (none lost to rounding to the tick), and a gap between calls is never
/// made up in a burst. Interval 0: due on every call.
///
///   LogSchedule schedule{100'000};        // research topics at 10 Hz
///   const auto due = schedule.due(now_us);
///   if (LogSchedule::has(due, LoggedTopic::VehicleAttitude)) log.log(attitude);
class LogSchedule {
 public:
  using Mask = std::uint32_t;  ///< bit index_of(t) = topic t
  static_assert(kLoggedTopicCount <= 32);

  /// PX4's topics at kPx4DefaultIntervals, kResearchTopics every `research_interval_us`.
  explicit constexpr LogSchedule(std::uint32_t research_interval_us) {
    for (const TopicInterval& e : kPx4DefaultIntervals)
      interval_us_[index_of(e.topic)] = e.interval_us;
    for (LoggedTopic t : kResearchTopics) interval_us_[index_of(t)] = research_interval_us;
  }

  /// The topics due at `now_us`; each one's next due time moves past `now_us`. Times must not
  /// go back (a topic written later than now is not due again before its next due time).
  constexpr Mask due(std::uint64_t now_us) {
    Mask m = 0;
    for (std::size_t i = 0; i < kLoggedTopicCount; ++i) {
      if (now_us < next_due_us_[i]) continue;
      m |= Mask{1} << i;
      const std::uint64_t interval = interval_us_[i];
      if (interval != 0) next_due_us_[i] = (now_us / interval + 1) * interval;
    }
    return m;
  }

  static constexpr bool has(Mask m, LoggedTopic t) { return ((m >> index_of(t)) & 1U) != 0; }

  constexpr std::uint32_t interval_us(LoggedTopic t) const { return interval_us_[index_of(t)]; }

 private:
  std::array<std::uint32_t, kLoggedTopicCount> interval_us_{};
  std::array<std::uint64_t, kLoggedTopicCount> next_due_us_{};  ///< all due at time 0
};

}  // namespace fc::ulog
