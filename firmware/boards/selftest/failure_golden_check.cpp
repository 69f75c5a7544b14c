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

FW_SELF_TEST(failure_chain_matches_host_golden_sequence) {
  static fc::FailureTable table;  // static: the table is large and lives for the whole run
  t.check(table.build_default(3, 300'000, 400'000).ok(),
          "default table (max order 3, p_loop 0.3, p_ground 0.4)");
  static fc::FailureChain chain{table};
  constexpr std::uint32_t kSecond = 1'000'000;
  chain.configure(fc::kGoldenSeed, kSecond);

  // 250 Hz ticks, switch on at 5 s: step k (from 1) is due k seconds after switch-on.
  std::size_t k = 0;
  bool states_match = true;
  bool times_match = true;
  for (std::uint64_t now = 0; k < fc::kGoldenStates.size() && now < 100ULL * kSecond; now += 4000) {
    const auto tr = chain.update(now, now >= 5ULL * kSecond);
    if (!tr || tr->kind != fc::ChainEventKind::Step) continue;
    if (tr->to != fc::kGoldenStates[k]) states_match = false;
    if (tr->since_on_us != (k + 1U) * std::uint64_t{kSecond}) times_match = false;
    ++k;
  }
  t.check(k == fc::kGoldenStates.size(), "50 steps within 100 s");
  t.check(states_match, "state sequence equals the host's golden sequence");
  t.check(times_match, "each step one period after the previous");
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
  constexpr std::uint32_t kSecond = 1'000'000;
  chain.configure(fc::kGoldenSeed, kSecond);
  std::size_t k = 0;
  bool states_match = true;
  bool sensors_failed = false;
  for (std::uint64_t now = 0; k < fc::kGoldenJointStates.size() && now < 100ULL * kSecond;
       now += 4000) {
    const auto tr = chain.update(now, now >= 5ULL * kSecond);
    if (!tr || tr->kind != fc::ChainEventKind::Step) continue;
    if (tr->to != fc::kGoldenJointStates[k] || tr->since_on_us != (k + 1U) * std::uint64_t{kSecond})
      states_match = false;
    sensors_failed = sensors_failed || (tr->mask & fc::kSensorComponents) != 0U;
    ++k;
  }
  t.check(k == fc::kGoldenJointStates.size(), "50 joint steps within 100 s");
  t.check(states_match, "joint state sequence and times equal the host's golden sequence");
  t.check(sensors_failed, "the sequence fails sensors");
}
