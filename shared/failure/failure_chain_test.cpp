// SPDX-License-Identifier: MIT
#include "shared/failure/failure_chain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shared/failure/failure_golden.hpp"

namespace {

using fc::ChainEventKind;
using fc::FailureChain;
using fc::FailureTable;
using fc::FailureTimelineEntry;

constexpr std::uint32_t kGoldenSeed = 42;
constexpr std::uint32_t kSecond = 1'000'000;

FailureTable default_table() {
  FailureTable t;
  EXPECT_TRUE(t.build_default(3, 300'000, 400'000).ok());
  return t;
}

std::vector<FailureTimelineEntry> read_golden() {
  std::ifstream in(std::string(FC_FAILURE_TESTDATA) + "/golden_seed42_default.csv");
  EXPECT_TRUE(in.good()) << "golden file missing";
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_us,state");
  std::vector<FailureTimelineEntry> out;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::uint64_t t = 0;
    unsigned s = 0;
    char comma = 0;
    ls >> t >> comma >> s;
    EXPECT_EQ(comma, ',') << line;
    out.push_back({t, static_cast<std::uint8_t>(s)});
  }
  return out;
}

// --- An independent re-implementation of the documented algorithm, written from the comments
// --- (not the code): SplitMix64 seeding, xoshiro128**, the transition rule of
// shared/failure/README.md, first-threshold sampling.
struct IndependentChain {
  std::uint32_t s[4];
  std::vector<unsigned> masks;
  std::vector<std::vector<std::uint64_t>> w;
  unsigned state = 0;

  explicit IndependentChain(std::uint32_t seed) {
    std::uint64_t x = seed;
    std::uint64_t words[2];
    for (auto& word : words) {
      x += 0x9E3779B97F4A7C15ULL;
      std::uint64_t z = x;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
      word = z ^ (z >> 31);
    }
    s[0] = std::uint32_t(words[0]);
    s[1] = std::uint32_t(words[0] >> 32);
    s[2] = std::uint32_t(words[1]);
    s[3] = std::uint32_t(words[1] >> 32);
    for (unsigned m = 0; m < 32; ++m) {
      if (std::popcount(m) <= 3 && (m & 3U) != 3U && (m & 12U) != 12U) masks.push_back(m);
    }
    std::stable_sort(masks.begin(), masks.end(),
                     [](unsigned a, unsigned b) { return std::popcount(a) < std::popcount(b); });
    const std::uint64_t one = 1ULL << 32;
    const std::uint64_t stay = (300000ULL << 32) / 1000000ULL;
    const std::uint64_t ground = (400000ULL << 32) / 1000000ULL;
    const std::size_t n = masks.size();
    w.assign(n, std::vector<std::uint64_t>(n, 0));
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::size_t> nb;
      for (std::size_t j = 1; j < n; ++j) {
        if (std::popcount(masks[i] ^ masks[j]) == 1) nb.push_back(j);
      }
      w[i][i] = stay;
      const std::uint64_t rest = i == 0 ? one - stay : one - stay - ground;
      if (i != 0) w[i][0] = ground;
      if (nb.empty()) w[i][0] += rest;
      for (std::size_t k = 0; k < nb.size(); ++k) {
        w[i][nb[k]] += rest / nb.size() + (k < rest % nb.size() ? 1 : 0);
      }
    }
  }
  std::uint32_t next() {
    auto rotl = [](std::uint32_t v, int k) { return std::uint32_t((v << k) | (v >> (32 - k))); };
    const std::uint32_t r = rotl(s[1] * 5, 7) * 9;
    const std::uint32_t t = s[1] << 9;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 11);
    return r;
  }
  unsigned step() {
    const std::uint64_t u = next();
    std::uint64_t cum = 0;
    for (std::size_t j = 0; j < w[state].size(); ++j) {
      cum += w[state][j];
      if (w[state][j] != 0 && u < cum) {
        state = unsigned(j);
        return state;
      }
    }
    ADD_FAILURE() << "ran off the row";
    return state;
  }
};

TEST(FailureChain, GoldenFirstFiftyStatesForSeed42) {
  const std::vector<FailureTimelineEntry> golden = read_golden();
  ASSERT_EQ(golden.size(), 50U);
  for (std::size_t k = 0; k < golden.size(); ++k) {
    EXPECT_EQ(golden[k].since_on_us, (k + 1) * std::uint64_t{kSecond});
  }

  // 0. The header copy for target builds agrees with the file.
  ASSERT_EQ(fc::kGoldenSeed, kGoldenSeed);
  for (std::size_t k = 0; k < golden.size(); ++k) EXPECT_EQ(fc::kGoldenStates[k], golden[k].state);

  // 1. The independent implementation agrees with the checked-in file.
  IndependentChain ref(kGoldenSeed);
  for (const auto& g : golden) EXPECT_EQ(ref.step(), g.state);

  // 2. The chain, driven through its timing at 250 Hz, produces the file.
  const FailureTable table = default_table();
  FailureChain chain(table);
  chain.configure(kGoldenSeed, kSecond);
  std::vector<FailureTimelineEntry> got;
  for (std::uint64_t now = 0; got.size() < golden.size(); now += 4000) {
    const auto t = chain.update(now, now >= 5 * kSecond);
    if (t && t->kind == ChainEventKind::Step) got.push_back({t->since_on_us, t->to});
  }
  for (std::size_t k = 0; k < golden.size(); ++k) {
    EXPECT_EQ(got[k].since_on_us, golden[k].since_on_us) << k;
    EXPECT_EQ(got[k].state, golden[k].state) << k;
  }

  // 3. The file is not trivial: it leaves ground and visits compound states.
  const auto compound = std::count_if(golden.begin(), golden.end(), [&](const auto& g) {
    return std::popcount(unsigned(table.mask(g.state))) >= 2;
  });
  EXPECT_GT(compound, 0);
}

TEST(FailureChain, StepsAtTheFirstTickAtOrAfterEachPeriodSinceSwitchOn) {
  const FailureTable table = default_table();
  FailureChain chain(table);
  chain.configure(7, kSecond);
  std::vector<fc::ChainTransition> events;
  for (std::uint64_t now = 0; now <= 13'000'000; now += 3000) {
    if (auto t = chain.update(now, now >= 10'000'000)) events.push_back(*t);
  }
  // Ticks every 3 ms: on at 10'002'000; step 1 due at 11'002'000 -> tick 11'004'000;
  // step 2 due at 12'002'000 -> tick 12'003'000.
  ASSERT_EQ(events.size(), 3U);
  EXPECT_EQ(events[0].kind, ChainEventKind::SwitchOn);
  EXPECT_EQ(events[0].time_us, 10'002'000U);
  EXPECT_EQ(events[1].kind, ChainEventKind::Step);
  EXPECT_EQ(events[1].time_us, 11'004'000U);
  EXPECT_EQ(events[1].since_on_us, 1'000'000U);
  EXPECT_EQ(events[1].step, 1U);
  EXPECT_EQ(events[2].time_us, 12'003'000U);
  EXPECT_EQ(events[2].since_on_us, 2'000'000U);
  EXPECT_EQ(events[2].from, events[1].to);
  EXPECT_EQ(events[2].mask, table.mask(events[2].to));
  EXPECT_EQ(chain.counters().switch_ons, 1U);
  EXPECT_EQ(chain.counters().steps, 2U);
}

TEST(FailureChain, SwitchOffReturnsToGroundAtOnceAndSwitchOnRestartsTheSequence) {
  const FailureTable table = default_table();
  FailureChain chain(table);
  chain.configure(kGoldenSeed, kSecond);
  const std::vector<FailureTimelineEntry> golden = read_golden();
  ASSERT_FALSE(golden.empty());
  // First step that fails something.
  const auto first_failed =
      std::find_if(golden.begin(), golden.end(), [](const auto& g) { return g.state != 0; });
  ASSERT_NE(first_failed, golden.end());
  const std::uint64_t t_fail = 100'000'000 + first_failed->since_on_us;

  std::uint64_t now = 100'000'000;
  (void)chain.update(now, true);
  for (; now < t_fail; now += 4000) (void)chain.update(now, true);
  (void)chain.update(t_fail, true);
  ASSERT_EQ(chain.state(), first_failed->state);
  ASSERT_NE(chain.mask(), 0U);

  const auto off = chain.update(t_fail + 4000, false);
  ASSERT_TRUE(off.has_value());
  EXPECT_EQ(off->kind, ChainEventKind::SwitchOff);
  EXPECT_EQ(off->from, first_failed->state);
  EXPECT_EQ(off->to, 0U);
  EXPECT_EQ(chain.state(), 0U);
  EXPECT_EQ(chain.mask(), 0U);
  EXPECT_FALSE(chain.update(t_fail + 8000, false).has_value()) << "off stays quiet";

  // Later, on again: the same sequence from the seed, relative to the new switch-on.
  const std::uint64_t t_on = 777'777'777;
  ASSERT_TRUE(chain.update(t_on, true).has_value());
  std::size_t k = 0;
  for (std::uint64_t t = t_on + 4000; k < 10; t += 4000) {
    if (auto e = chain.update(t, true)) {
      EXPECT_EQ(e->to, golden[k].state);
      EXPECT_EQ(e->since_on_us, golden[k].since_on_us);
      ++k;
    }
  }
}

TEST(FailureChain, ReplayingARecordedTimelineReproducesItTickForTick) {
  const FailureTable table = default_table();
  FailureChain recorder(table);
  recorder.configure(1234, kSecond);
  std::vector<FailureTimelineEntry> timeline;
  std::vector<std::uint8_t> recorded_states;
  for (std::uint64_t now = 0; now < 60 * std::uint64_t{kSecond}; now += 4000) {
    const auto e = recorder.update(now, now >= 2'500'000);
    if (e && e->kind == ChainEventKind::Step) timeline.push_back({e->since_on_us, e->to});
    recorded_states.push_back(recorder.state());
  }
  ASSERT_GT(timeline.size(), 50U);

  FailureChain player(table);
  player.configure(99, kSecond);  // a different seed: replay must not sample
  ASSERT_EQ(player.set_replay(timeline), fc::TimelineError::None);
  std::size_t i = 0;
  for (std::uint64_t now = 0; now < 60 * std::uint64_t{kSecond}; now += 4000, ++i) {
    (void)player.update(now, now >= 2'500'000);
    ASSERT_EQ(player.state(), recorded_states[i]) << "tick " << i;
  }
  EXPECT_EQ(player.counters().replayed, timeline.size());
  EXPECT_EQ(player.counters().steps, 0U);
}

TEST(FailureChain, TheWordDrawnAheadGivesTheSameSteps) {
  // `ahead` is updated every 4 ms, so it draws each step's word and samples its state on a
  // tick without a step; `plain` is updated only on the ticks where `ahead` had an event, so it
  // never has such a tick and draws at the step, as without drawing ahead. A replay set and
  // cleared mid-flight (the step after it samples the word drawn ahead from the replayed state)
  // and a switch-off and -on come between.
  const FailureTable table = default_table();
  FailureChain ahead(table);
  FailureChain plain(table);
  ahead.configure(77, kSecond);
  plain.configure(77, kSecond);
  const std::vector<FailureTimelineEntry> replay{{19'500'000, 5}};
  std::size_t events = 0;
  for (std::uint64_t now = 0; now < 70 * std::uint64_t{kSecond}; now += 4000) {
    if (now == 20 * std::uint64_t{kSecond}) {
      ASSERT_EQ(ahead.set_replay(replay), fc::TimelineError::None);
      ASSERT_EQ(plain.set_replay(replay), fc::TimelineError::None);
    }
    if (now == 25 * std::uint64_t{kSecond}) {
      ASSERT_EQ(ahead.set_replay({}), fc::TimelineError::None);
      ASSERT_EQ(plain.set_replay({}), fc::TimelineError::None);
    }
    const bool on = now >= kSecond && (now < 40 * std::uint64_t{kSecond} || now >= 45'000'000);
    const auto a = ahead.update(now, on);
    if (!a) continue;
    ++events;
    const auto p = plain.update(now, on);
    ASSERT_TRUE(p.has_value()) << now;
    EXPECT_EQ(a->kind, p->kind) << now;
    EXPECT_EQ(a->from, p->from) << now;
    EXPECT_EQ(a->to, p->to) << now;
    EXPECT_EQ(a->step, p->step) << now;
    EXPECT_EQ(a->since_on_us, p->since_on_us) << now;
  }
  EXPECT_GT(events, 60U);
  EXPECT_EQ(ahead.counters().changes, plain.counters().changes);
  EXPECT_EQ(ahead.counters().replayed, 1U);
}

TEST(FailureChain, BadTimelinesAreRejected) {
  const FailureTable table = default_table();
  FailureChain chain(table);
  const std::vector<FailureTimelineEntry> out_of_range{{1000, 18}};
  EXPECT_EQ(chain.set_replay(out_of_range), fc::TimelineError::StateOutOfRange);
  const std::vector<FailureTimelineEntry> backwards{{2000, 1}, {1000, 2}};
  EXPECT_EQ(chain.set_replay(backwards), fc::TimelineError::TimeNotIncreasing);
  EXPECT_FALSE(chain.replaying());
}

TEST(FailureChain, LateTicksAreCountedAndCaughtUpOneStepPerUpdate) {
  const FailureTable table = default_table();
  FailureChain chain(table);
  chain.configure(5, kSecond);
  (void)chain.update(0, true);
  const auto a = chain.update(3'500'000, true);  // three steps due
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->since_on_us, 1'000'000U);
  EXPECT_EQ(chain.counters().late_steps, 1U) << "2.5 s late";
  EXPECT_EQ(chain.update(3'504'000, true)->since_on_us, 2'000'000U);
  EXPECT_EQ(chain.counters().late_steps, 2U) << "1.504 s late";
  EXPECT_EQ(chain.update(3'508'000, true)->since_on_us, 3'000'000U);
  EXPECT_FALSE(chain.update(3'512'000, true).has_value());
  EXPECT_EQ(chain.counters().steps, 3U);
}

}  // namespace
