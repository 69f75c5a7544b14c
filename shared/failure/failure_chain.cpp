// SPDX-License-Identifier: MIT
// Integer only (part of the Cortex-M3 no-float proof): switch logic, timing, sampling, replay.
#include "shared/failure/failure_chain.hpp"

#include "shared/failure/joint_failure_table.hpp"

namespace fc {

std::string_view to_string(ChainEventKind k) {
  switch (k) {
    case ChainEventKind::SwitchOn:
      return "switch_on";
    case ChainEventKind::Step:
      return "step";
    case ChainEventKind::Replay:
      return "replay";
    case ChainEventKind::SwitchOff:
      return "switch_off";
  }
  return "?";
}

std::string_view to_string(TimelineError e) {
  switch (e) {
    case TimelineError::None:
      return "ok";
    case TimelineError::StateOutOfRange:
      return "state index outside the failure table";
    case TimelineError::TimeNotIncreasing:
      return "times must not decrease";
  }
  return "unknown error";
}

template <class Table>
void BasicFailureChain<Table>::configure(std::uint32_t seed, std::uint32_t step_period_us) {
  seed_ = seed;
  period_us_ = step_period_us == 0U ? 1U : step_period_us;  // a zero period would step every tick
  active_ = false;
  sampling_ = false;
  state_ = 0;
  seeded_.reseed(seed_);
  rng_ = seeded_;
  next_ready_ = false;
}

template <class Table>
void BasicFailureChain<Table>::draw_next() {
  next_u_ = rng_.next();
  next_from_ = state_;
  next_to_ = table_->sample(state_, next_u_);
  next_ready_ = true;
}

template <class Table>
TimelineError BasicFailureChain<Table>::set_replay(std::span<const FailureTimelineEntry> timeline) {
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    if (timeline[i].state >= table_->size()) return TimelineError::StateOutOfRange;
    if (i > 0 && timeline[i].since_on_us < timeline[i - 1].since_on_us) {
      return TimelineError::TimeNotIncreasing;
    }
  }
  timeline_ = timeline;
  cursor_ = 0;
  sampling_ = active_ && timeline_.empty();
  return TimelineError::None;
}

template <class Table>
bool BasicFailureChain<Table>::update_edge(std::uint64_t now_us, bool switch_on, Transition& t) {
  t.time_us = now_us;
  t.from = state_;

  if (!switch_on) {
    if (!active_) return false;
    active_ = false;
    sampling_ = false;
    state_ = 0;
    t.kind = ChainEventKind::SwitchOff;
    t.since_on_us = now_us >= on_since_us_ ? now_us - on_since_us_ : 0U;
    t.step = step_index_;
    t.to = 0;
    t.mask = table_->mask(0);
    return true;
  }

  if (!active_) {
    // Re-seed at every switch-on: the sequence depends only on the seed and time since switch-on.
    active_ = true;
    sampling_ = timeline_.empty();
    rng_ = seeded_;
    next_ready_ = false;
    state_ = 0;
    on_since_us_ = now_us;
    due_us_ = now_us + period_us_;
    counters_.steps += step_index_;  // the last switch-on's steps (counters())
    step_index_ = 0;
    cursor_ = 0;
    ++counters_.switch_ons;
    t.kind = ChainEventKind::SwitchOn;
    t.since_on_us = 0;
    t.step = 0;
    t.to = 0;
    t.mask = table_->mask(0);
    return true;
  }

  if (!timeline_.empty()) {
    // A clock that went backwards would make the unsigned difference huge: treat it as no time.
    const std::uint64_t since_on = now_us >= on_since_us_ ? now_us - on_since_us_ : 0U;
    if (cursor_ >= timeline_.size() || since_on < timeline_[cursor_].since_on_us) return false;
    const FailureTimelineEntry& e = timeline_[cursor_++];
    state_ = e.state;
    ++counters_.replayed;
    if (state_ != t.from) ++counters_.changes;
    t.kind = ChainEventKind::Replay;
    t.since_on_us = e.since_on_us;
    t.step = static_cast<std::uint32_t>(cursor_);
    t.to = state_;
    t.mask = table_->mask(state_);
    return true;
  }

  if (!due(now_us)) return false;
  t.mask = step_due(now_us, t);
  return true;
}

template class BasicFailureChain<FailureTable>;
template class BasicFailureChain<JointFailureTable>;

}  // namespace fc
