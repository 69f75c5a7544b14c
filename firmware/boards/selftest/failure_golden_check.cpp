// SPDX-License-Identifier: MIT
// On target: the failure chain for seed 42 draws, on the Cortex-M7, the same state
// sequence at the same times as the host's golden file (shared/failure/testdata, mirrored in
// failure_golden.hpp and checked against the file by the host test).
#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/boards/common/self_test.hpp"
#include "shared/failure/failure_chain.hpp"
#include "shared/failure/failure_golden.hpp"
#include "shared/failure/failure_system.hpp"
#include "shared/failure/failure_table.hpp"
#include "shared/failure/joint_failure_table.hpp"

namespace {

/// One replay of a chain for seed 42 against its golden state sequence.
template <class Mask>
struct GoldenReplay {
  std::size_t steps = 0;     ///< steps drawn within 100 s (at most the golden count)
  bool states_match = true;  ///< step k drew the golden state k
  bool times_match = true;   ///< step k (from 1) came k seconds after switch-on
  Mask failed_union = 0;     ///< every component failed at some step
};

/// 250 Hz ticks, switch on at 5 s, one step per second: the host's golden files were drawn so.
/// Chain is FailureChain or JointFailureChain.
template <class Chain, std::size_t N>
GoldenReplay<typename Chain::Mask> replay_golden(Chain& chain,
                                                 const std::array<std::uint8_t, N>& golden) {
  constexpr std::uint32_t kSecond = 1'000'000;
  chain.configure(fc::kGoldenSeed, kSecond);
  GoldenReplay<typename Chain::Mask> r;
  for (std::uint64_t now = 0; r.steps < N && now < 100ULL * kSecond; now += 4000) {
    const auto tr = chain.update(now, now >= 5ULL * kSecond);
    if (!tr || tr->kind != fc::ChainEventKind::Step) continue;
    if (tr->to != golden[r.steps]) r.states_match = false;
    if (tr->since_on_us != (r.steps + 1U) * std::uint64_t{kSecond}) r.times_match = false;
    r.failed_union = static_cast<typename Chain::Mask>(r.failed_union | tr->mask);
    ++r.steps;
  }
  return r;
}

}  // namespace

FW_SELF_TEST(failure_chain_matches_host_golden_sequence) {
  static fc::FailureTable table;  // static: the table is large and lives for the whole run
  t.check(table.build_default(3, 300'000, 400'000).ok(),
          "default table (max order 3, p_loop 0.3, p_ground 0.4)");
  static fc::FailureChain chain{table};
  const auto r = replay_golden(chain, fc::kGoldenStates);
  t.check(r.steps == fc::kGoldenStates.size(), "50 steps within 100 s");
  t.check(r.states_match, "state sequence equals the host's golden sequence");
  t.check(r.times_match, "each step one period after the previous");
}

// The effect stream on target: hard-over signs and random stuck positions for seed 42 are the
// host's, to the bit (failure_golden.hpp; the host test checks the header against the stream).
FW_SELF_TEST(failure_effects_match_host_golden_values) {
  static fc::FailureSystem sys;  // static: large, lives for the whole run
  static std::array<fc::GoldenOnset, fc::kGoldenOnsets.size()> got{};
  t.check(fc::collect_golden_onsets(sys, got) == got.size(), "16 onsets within 100 s");
  bool same = true;
  for (std::size_t k = 0; k < got.size(); ++k) {
    same = same && got[k].step == fc::kGoldenOnsets[k].step &&
           got[k].actuator == fc::kGoldenOnsets[k].actuator &&
           got[k].bits == fc::kGoldenOnsets[k].bits;
  }
  t.check(same, "stuck values (hard-over signs, random positions) equal the host's bits");
}

// The joint chain (actuators and sensors, default joint rules: 184 states) for seed 42 draws on
// the Cortex-M7 the host's joint golden sequence (testdata/golden_seed42_joint.csv).
FW_SELF_TEST(joint_failure_chain_matches_host_golden_sequence) {
  static fc::JointFailureTable table;  // static: about 12 KB, lives for the whole run
  t.check(table.build(fc::JointRules{}).ok() && table.size() == 184U,
          "default joint table (184 states)");
  static fc::JointFailureChain chain{table};
  const auto r = replay_golden(chain, fc::kGoldenJointStates);
  t.check(r.steps == fc::kGoldenJointStates.size(), "50 joint steps within 100 s");
  t.check(r.states_match && r.times_match,
          "joint state sequence and times equal the host's golden sequence");
  t.check((r.failed_union & fc::kSensorComponents) != 0U, "the sequence fails sensors");
}
