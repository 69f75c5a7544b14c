// SPDX-License-Identifier: MIT
#include "sim/failure/failure_observations.hpp"

#include <fmt/core.h>

namespace sim {

std::string where_text(const ObservedSegment& s, std::uint64_t where) {
  switch (s.where_kind) {
    case ObservedSegment::Where::Line:
      return fmt::format("{}:{}", s.source, where);
    case ObservedSegment::Where::Entry:
      return fmt::format("{}: entry {}", s.source, where);
    case ObservedSegment::Where::Byte:
      break;
  }
  return fmt::format("{}: byte {}", s.source, where);
}

TransitionCounts count_transitions(std::span<const ObservedSegment> segments,
                                   std::uint32_t step_period_us) {
  TransitionCounts c;
  const std::uint64_t period = step_period_us;
  for (std::size_t si = 0; si < segments.size(); ++si) {
    const ObservedSegment& s = segments[si];
    const std::uint64_t steps_before = c.steps;
    const auto add = [&](std::uint8_t from, std::uint8_t to, std::uint64_t k, std::uint64_t where) {
      if (k == 0) return;
      if (c.n[from][to] == 0) c.first[from][to] = {static_cast<std::uint32_t>(si), where};
      c.n[from][to] += k;
      c.steps += k;
      if (from == 0) c.from_ground += k;
    };
    std::uint64_t cell = 0;  // the open cell
    std::uint8_t last = 0;   // the state of the cell before it (cell > 0)
    std::uint8_t cur = s.initial_mask;
    std::uint8_t opened = cur;  // the state the open cell started with
    std::uint64_t where = s.obs.empty() ? 0 : s.obs.front().where;
    c.observed_masks |= 1U << cur;
    const auto advance_to = [&](std::uint64_t target) {
      // Closes the open cell, then holds its state through the cells up to `target` (opened).
      if (target <= cell) return;
      if (cell > 0) add(last, cur, 1, where);
      add(cur, cur, target - cell - 1, where);
      c.cells += target - cell;
      last = cur;
      cell = target;
      opened = cur;
    };
    for (const FailureObservation& o : s.obs) {
      advance_to((o.t_us - s.origin_us) / period);
      if (o.mask != cur) {
        if (cur != opened) ++c.collapsed;
        cur = o.mask;
        c.observed_masks |= 1U << cur;
      }
      where = o.where;
      ++c.observations;
    }
    const std::uint64_t end = s.end_us.value_or(s.obs.empty() ? s.origin_us : s.obs.back().t_us);
    advance_to((end - s.origin_us) / period);
    if (cell > 0) add(last, cur, 1, where);
    c.cells += 1;  // cell 0
    ++c.segments;
    c.segment_steps.emplace_back(s.initial_mask, c.steps - steps_before);
  }
  return c;
}

}  // namespace sim
