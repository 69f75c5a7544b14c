// SPDX-License-Identifier: MIT
#include "shared/failsafe/gate_rejection_monitor.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace {

constexpr std::uint32_t kDtUs = 4000;
constexpr fc::GateRejectionConfig kCfg{1'000'000, 3};

TEST(GateRejectionMonitor, ASensorRefusedForTheTimeFailsOneSecondAfterItsLastFusedSample) {
  fc::GateRejectionMonitor m(kCfg);
  std::uint32_t fused = 10, rejected = 0;
  EXPECT_FALSE(m.update(kDtUs, fused, rejected));
  // A sample every 50 ms: fused until k = 100, refused after.
  std::uint32_t k = 1;
  for (; k < 2000; ++k) {
    if (k % 12 == 0) (k <= 100 ? fused : rejected) += 1;
    if (m.update(kDtUs, fused, rejected)) break;
  }
  ASSERT_TRUE(m.failed());
  // The last fused sample at k = 96: 1 s (250 updates) later.
  EXPECT_EQ(k, 96U + 250U);
  EXPECT_TRUE(m.update(kDtUs, fused + 1, rejected));  // latched
  m.reset();
  EXPECT_FALSE(m.failed());
}

TEST(GateRejectionMonitor, ASilentSensorOrAnOccasionalRefusalIsNoFault) {
  fc::GateRejectionMonitor silent(kCfg), occasional(kCfg);
  std::uint32_t fused = 0, rejected = 0;
  silent.update(kDtUs, 5, 2);
  occasional.update(kDtUs, fused, rejected);
  for (std::uint32_t k = 1; k < 5000; ++k) {
    // Silent: two refusals, then nothing delivered for 20 s.
    EXPECT_FALSE(silent.update(kDtUs, 5, 2));
    // One sample in ten refused.
    if (k % 12 == 0) ((k / 12) % 10 == 0 ? rejected : fused) += 1;
    EXPECT_FALSE(occasional.update(kDtUs, fused, rejected));
  }
  EXPECT_GE(silent.unfused_us(), 19'000'000U);
}

TEST(GateRejectionMonitor, CountersThatGoBackRestartTheWindow) {
  fc::GateRejectionMonitor m(kCfg);
  m.update(kDtUs, 50, 0);
  for (std::uint32_t k = 1; k < 200; ++k) m.update(kDtUs, 50, k);  // 0.8 s refused
  EXPECT_FALSE(m.update(kDtUs, 0, 0));                             // the counts restarted
  for (std::uint32_t k = 1; k < 200; ++k) EXPECT_FALSE(m.update(kDtUs, 0, k));
  for (std::uint32_t k = 200; k < 260; ++k) m.update(kDtUs, 0, k);
  EXPECT_TRUE(m.failed());
}

}  // namespace
