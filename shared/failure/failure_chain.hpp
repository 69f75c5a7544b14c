// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <utility>

#include "shared/failure/failure_table.hpp"
#include "shared/failure/failure_timeline_entry.hpp"
#include "shared/failure/joint_failure_table.hpp"
#include "shared/failure/xoshiro128ss.hpp"

namespace fc {

enum class ChainEventKind : std::uint8_t {
  SwitchOn,   ///< switch turned on: re-seeded, in ground
  Step,       ///< a sampled step (every step, also when the state stays)
  Replay,     ///< a timeline entry was applied
  SwitchOff,  ///< switch turned off: back to ground at once
};

std::string_view to_string(ChainEventKind k);

/// What one update of the chain did; Mask is the table's mask type (a byte of actuators, or the
/// joint chain's ComponentMask).
template <class Mask>
struct BasicChainTransition {
  ChainEventKind kind = ChainEventKind::Step;
  std::uint64_t time_us = 0;      ///< the update's time (the caller's clock), us
  std::uint64_t since_on_us = 0;  ///< nominal time since switch-on (k * step_period for steps), us
  std::uint32_t step = 0;         ///< steps since switch-on (1 for the first)
  std::uint8_t from = 0;          ///< state index before
  std::uint8_t to = 0;            ///< state index after
  Mask mask = 0;                  ///< failed components after (bit i = actuator i, then sensors)
};
using ChainTransition = BasicChainTransition<std::uint8_t>;

enum class TimelineError : std::uint8_t { None, StateOutOfRange, TimeNotIncreasing };
std::string_view to_string(TimelineError e);

/// Counters for logs and health checks.
struct ChainCounters {
  std::uint32_t switch_ons = 0;
  std::uint32_t steps = 0;       ///< sampled steps since boot
  std::uint32_t changes = 0;     ///< steps or replays that changed the state
  std::uint32_t replayed = 0;    ///< timeline entries applied
  std::uint32_t late_steps = 0;  ///< steps taken more than one period late (caller ticked slowly)
};

/// The compound failure Markov chain. Integer only. While the switch is on it steps every
/// step_period of time since switch-on; at switch-on it re-seeds from `seed`, so the state sequence
/// depends only on the seed and the time since switch-on (every controller meets the same one).
/// One step per update: if the caller skips periods, the chain catches up one step per update.
/// Table is FailureTable (the actuator chain) or JointFailureTable (actuators and sensors); both
/// instances are compiled in failure_chain.cpp.
template <class Table>
class BasicFailureChain {
 public:
  using Mask = decltype(std::declval<const Table&>().mask(0));
  using Transition = BasicChainTransition<Mask>;

  /// `table` must outlive the chain (it is a member of FailureSystem).
  explicit BasicFailureChain(const Table& table) : table_(&table) {}

  /// Takes effect at once: back to ground, inactive until the next switch-on.
  void configure(std::uint32_t seed, std::uint32_t step_period_us);

  /// Replay `timeline` (caller-owned, must outlive its use) instead of sampling; empty = sample.
  /// Rejected (nothing changes) when a state is outside the table or times decrease.
  TimelineError set_replay(std::span<const FailureTimelineEntry> timeline);

  /// Call every tick with the switch state. True when something happened, written to `out`
  /// (every field); false leaves `out` unspecified. The failure system's tick path: no optional
  /// to build and copy. Inline: the tick that only checks the schedule and the sampled step are
  /// the 250 Hz path; the switch edges and the replay are out of line (update_edge).
  bool update(std::uint64_t now_us, bool switch_on, Transition& out) {
    if (!switch_on || !sampling_) return update_edge(now_us, switch_on, out);
    return update_sampling(now_us, out);
  }
  /// True when update() with the switch on takes the sampled path: active, no timeline (one
  /// flag for the two, kept where either changes).
  bool sampling() const { return sampling_; }
  /// update() with the switch on while sampling(): the step, if one is due (never a switch
  /// edge, so a caller that tested sampling() knows the kind is Step).
  bool update_sampling(std::uint64_t now_us, Transition& out) {
    if (!due(now_us)) {
      prepare_next();
      return false;
    }
    out.mask = step_due(now_us, out);
    return true;
  }
  /// While sampling(), on a tick without a step: the next step's word drawn and its state
  /// sampled ahead if not yet (once after each step: see next_ready_), so the step's tick takes
  /// them. The same word of the same stream from the same state: the same step.
  void prepare_next() {
    if (!next_ready_) draw_next();
  }
  /// While sampling(): a step is due at now_us. due_us_ = on_since_us_ + the next step's time:
  /// one compare instead of the time since switch-on. A clock that went backwards is below it
  /// too (no step, as "no time passed"). Exact while the caller's clock stays below 2^64 us
  /// minus the flight's time since switch-on.
  bool due(std::uint64_t now_us) const { return now_us >= due_us_; }
  /// The sampled step, when due(now_us) while sampling(): writes every field of `t` but the
  /// mask (of any mask type: the failure system records the joint chain's actuator bits there)
  /// and returns the new state's mask.
  template <class M>
  Mask step_due(std::uint64_t now_us, BasicChainTransition<M>& t) {
    const std::uint8_t from = state_;
    // Late: since_on >= next_step + period, i.e. now - due >= period, i.e. now >= the next due
    // (now >= due here, and the sum stays below 2^64: see due()).
    due_us_ += period_us_;
    if (now_us >= due_us_) ++counters_.late_steps;
    t.time_us = now_us;
    const std::uint32_t step = ++step_index_;
    // Step k is due k periods after switch-on: one 32 x 32 -> 64-bit multiply (a single UMULL on
    // the M7) instead of a 64-bit running sum loaded, added and stored every step.
    t.since_on_us = std::uint64_t{step} * period_us_;
    t.step = step;
    const std::uint8_t to =
        next_ready_ && next_from_ == from ? next_to_ : table_->sample(from, next_word());
    next_ready_ = false;
    state_ = to;
    if (to != from) ++counters_.changes;
    t.kind = ChainEventKind::Step;
    t.from = from;
    t.to = to;
    return table_->mask(to);
  }
  /// The same, returning what happened, if anything.
  std::optional<Transition> update(std::uint64_t now_us, bool switch_on) {
    Transition t{};
    if (!update(now_us, switch_on, t)) return std::nullopt;
    return t;
  }

  /// One bare sampled step from the current state (statistics tests; no timing, no counters).
  std::uint8_t step() {
    state_ = table_->sample(state_, next_word());
    next_ready_ = false;
    return state_;
  }
  /// Re-seed and return to ground without touching the switch logic (statistics tests).
  void restart() {
    rng_ = seeded_;
    next_ready_ = false;
    state_ = 0;
  }

  std::uint8_t state() const { return state_; }
  Mask mask() const { return table_->mask(state_); }
  bool active() const { return active_; }
  bool replaying() const { return !timeline_.empty(); }
  std::uint32_t seed() const { return seed_; }
  std::uint32_t step_period_us() const { return period_us_; }
  /// The counters; `steps` is kept as the steps of the earlier switch-ons plus this one's
  /// (step_index_), so that a step adds to one counter only.
  ChainCounters counters() const {
    ChainCounters c = counters_;
    c.steps += step_index_;
    return c;
  }

 private:
  /// Switch off, switch on, or a replayed entry: the rare part of update().
  bool update_edge(std::uint64_t now_us, bool switch_on, Transition& out);
  /// prepare_next()'s work (out of line: once after each step).
  void draw_next();
  /// The stream's next word: the one drawn ahead if there is one.
  std::uint32_t next_word() { return next_ready_ ? next_u_ : rng_.next(); }

  const Table* table_;
  Xoshiro128ss rng_{};
  /// The generator right after reseed(seed_), kept from configure(): a switch-on copies it
  /// instead of running SplitMix64 in the 250 Hz tick.
  Xoshiro128ss seeded_{};
  std::span<const FailureTimelineEntry> timeline_{};
  std::uint32_t seed_ = 0;
  std::uint32_t period_us_ = 1'000'000;
  std::uint64_t on_since_us_ = 0;  ///< switch-on time, caller's clock
  /// next step on the caller's clock: on_since_us_ + (step_index_ + 1) * period_us_
  std::uint64_t due_us_ = 0;
  std::uint32_t step_index_ = 0;
  std::size_t cursor_ = 0;  ///< next timeline entry
  std::uint8_t state_ = 0;
  /// Drawn ahead (prepare_next): the stream's next word next_u_, and the state it samples from
  /// next_from_, next_to_. A step from another state (a replayed entry or a switch-off came
  /// between) samples the same word from its own state; a re-seed drops it.
  bool next_ready_ = false;
  std::uint8_t next_from_ = 0;
  std::uint8_t next_to_ = 0;
  std::uint32_t next_u_ = 0;
  bool active_ = false;
  bool sampling_ = false;     ///< active_ and timeline_ empty: update()'s sampled path
  ChainCounters counters_{};  ///< steps: of the switch-ons before this one (see counters())
};

extern template class BasicFailureChain<FailureTable>;
extern template class BasicFailureChain<JointFailureTable>;

/// The actuator-only chain (the default).
class FailureChain : public BasicFailureChain<FailureTable> {
 public:
  using BasicFailureChain<FailureTable>::BasicFailureChain;
};
/// The joint chain over actuators and sensors.
class JointFailureChain : public BasicFailureChain<JointFailureTable> {
 public:
  using BasicFailureChain<JointFailureTable>::BasicFailureChain;
};

}  // namespace fc
