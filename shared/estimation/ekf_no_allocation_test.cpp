// SPDX-License-Identifier: MIT
// Proves that the estimator allocates nothing: alignment, every fusion, the output predictor, a
// divergence reset and GPS samples far from the estimate all run inside the counting allocator's
// scope (shared/core/testing/allocation_counter.hpp).
#include <gtest/gtest.h>

#include "shared/core/testing/allocation_counter.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include "shared/estimation/ekf.hpp"
#include "shared/estimation/testing/synthetic_flight.hpp"

namespace {

using fc::testing::NoAllocationScope;

TEST(EkfNoAllocation, CounterSeesAllocations) {
  NoAllocationScope scope;
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(scope.operator_new_calls(), 1U);
}

TEST(EkfNoAllocation, AlignFuseResetAndPredict) {
  fc::testing::SyntheticFlight f;
  f.turn_start_s = 5.0F;
  f.yaw_rate_rad_s = 0.2F;
  f.wind_ne_m_s = {2.0F, 1.0F};
  fc::EkfConfig c;
  c.gps_delay_us = f.gps_delay_us;
  c.airspeed_delay_us = 0;
  auto ekf = std::make_unique<fc::Ekf>(c);  // constructed outside the scope
  NoAllocationScope scope;
  f.run(*ekf, 10.0F);
  fc::ImuSample absurd = f.imu();
  absurd.accel_m_s2 = {3e30F, 3e30F, 3e30F};
  ekf->update(absurd);
  ekf->push_baro({f.now_us, std::numeric_limits<float>::quiet_NaN()});
  f.now_us += f.tick_us;
  for (int k = 0; k < 5 * 250; ++k) {
    if (f.due(200'000)) {
      ekf->push_gps({f.now_us, Eigen::Vector3f(500.0F, 0.0F, 0.0F), Eigen::Vector3f::Zero()});
    }
    ekf->update(f.imu());
    f.now_us += f.tick_us;
  }
  EXPECT_EQ(scope.operator_new_calls(), 0U);
  EXPECT_EQ(scope.malloc_calls(), 0U);
  EXPECT_GE(ekf->status().filter_reset_count, 1U);
  EXPECT_GT(ekf->status().mag.fused, 0U);
  EXPECT_GT(ekf->status().airspeed.fused, 0U);
  EXPECT_TRUE(ekf->output().q_nb.coeffs().allFinite());
}

}  // namespace
