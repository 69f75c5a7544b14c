// SPDX-License-Identifier: MIT
#include "shared/failsafe/loss_monitor.hpp"

#include <gtest/gtest.h>

namespace {

TEST(LossMonitor, NothingLostBeforeAFirstArrival) {
  fc::LossMonitor m(500'000);
  EXPECT_EQ(m.update(10'000'000), fc::LossChange::None);
  EXPECT_FALSE(m.lost());
}

TEST(LossMonitor, EntryAfterTheBoundAndExitOnArrivalEachOnce) {
  fc::LossMonitor m(500'000);
  m.arrived(1'000'000);
  EXPECT_EQ(m.update(1'500'000), fc::LossChange::None);  // exactly the bound
  EXPECT_EQ(m.update(1'500'001), fc::LossChange::Lost);
  EXPECT_TRUE(m.lost());
  EXPECT_EQ(m.update(3'000'000), fc::LossChange::None);
  m.arrived(3'000'000);
  EXPECT_EQ(m.update(3'000'000), fc::LossChange::Regained);
  EXPECT_FALSE(m.lost());
  EXPECT_EQ(m.update(3'100'000), fc::LossChange::None);
}

TEST(LossMonitor, ClockBehindTheLastArrivalIsNoLoss) {
  fc::LossMonitor m(500'000);
  m.arrived(5'000'000);
  EXPECT_EQ(m.update(1'000), fc::LossChange::None);
}

}  // namespace
