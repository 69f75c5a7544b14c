// SPDX-License-Identifier: MIT
// Proves that no update() of the position-control path allocates: Eigen's run-time malloc check
// is switched off (EIGEN_RUNTIME_NO_MALLOC, an assert on any Eigen heap use) and a replaced global
// operator new counts every other allocation.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <optional>

#include "shared/control/l1_controller.hpp"
#include "shared/control/launch_detector.hpp"
#include "shared/control/mission_controller.hpp"
#include "shared/control/position_controller.hpp"
#include "shared/control/position_params.hpp"
#include "shared/control/tecs.hpp"

#include "shared/core/testing/allocation_counter.hpp"

namespace {

using fc::MissionCommand;

fc::MissionItem item(MissionCommand c, float n, float e, float alt) {
  fc::MissionItem it;
  it.command = c;
  it.north_m = n;
  it.east_m = e;
  it.alt_m = alt;
  return it;
}

class NoAllocation : public ::testing::Test {
 protected:
  void begin() { scope_.emplace(); }
  /// Allocations of either kind since begin().
  long end() {
    const long n = static_cast<long>(scope_->allocations());
    scope_.reset();
    return n;
  }

 private:
  std::optional<fc::testing::NoAllocationScope> scope_;
};

TEST_F(NoAllocation, CounterWorks) {
  // The counter must see an allocation, or the tests below could not fail.
  begin();
  void* volatile p = ::operator new(16);  // a direct call: a new-expression pair may be elided
  const long n = end();
  ::operator delete(p);
  EXPECT_GE(n, 1);
  if (fc::testing::kCountsMalloc) {
    const std::size_t before = fc::testing::g_malloc_calls.load();
    void* volatile q = std::malloc(32);
    EXPECT_EQ(fc::testing::g_malloc_calls.load() - before, 1U);
    std::free(q);
  }
}

TEST_F(NoAllocation, BuildingBlocks) {
  fc::L1Controller l1;
  fc::Tecs tecs;
  fc::LaunchDetector launch(fc::LaunchConfig{true, 30.0F, 0.05F, 0.5F, 0.5F});
  fc::MissionController mc;
  const std::array<fc::MissionItem, 3> m{item(MissionCommand::Takeoff, 100, 0, 30),
                                         item(MissionCommand::LoiterTime, 300, 0, 30),
                                         item(MissionCommand::ReturnToLaunch, 0, 0, 0)};
  ASSERT_TRUE(mc.load(m).ok());
  fc::TecsInput in;
  in.altitude_m = 20.0F;
  in.airspeed_eas_m_s = 14.0F;
  in.airspeed_valid = true;
  in.in_air = true;
  fc::TecsDemand d;
  d.altitude_sp_m = 50.0F;

  begin();
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector2f p(static_cast<float>(i), 3.0F);
    l1.navigate_waypoints(Eigen::Vector2f::Zero(), Eigen::Vector2f(500, 0), p,
                          Eigen::Vector2f(15, 1), 0.02F);
    l1.navigate_loiter(Eigen::Vector2f::Zero(), p, 60.0F, -1, Eigen::Vector2f(1, 15), 0.02F);
    l1.navigate_heading(0.3F, 0.1F, Eigen::Vector2f(15, 1), 0.02F);
    l1.navigate_level_flight(0.1F, 0.02F);
    d.climbout = (i % 2) == 0;
    tecs.update(in, d, 0.02F);
    launch.update(0.02F, i < 10 ? 40.0F : 0.0F);
    mc.update(p, 30.0F, 40.0F, 0.02F);
    mc.command_rtl(p, 30.0F);
  }
  EXPECT_EQ(end(), 0);
}

TEST_F(NoAllocation, PositionControllerThroughAMission) {
  fc::PositionControllerConfig c;
  c.launch.enabled = true;
  fc::PositionController pc(c);
  const std::array<fc::MissionItem, 4> m{item(MissionCommand::Takeoff, 200, 0, 30),
                                         item(MissionCommand::Waypoint, 400, 0, 40),
                                         item(MissionCommand::LoiterTime, 400, 400, 40),
                                         item(MissionCommand::ReturnToLaunch, 0, 0, 0)};
  ASSERT_TRUE(pc.load_mission(m).ok());
  fc::VehicleState s;
  s.airspeed_valid = true;

  begin();
  for (int i = 0; i < 3000; ++i) {
    // Rail, launch pulse, then a crude straight climb: enough to visit pre-launch, climbout,
    // take-off navigation and waypoint code paths.
    s.accel_b.x() = (i >= 10 && i < 20) ? 40.0F : 0.0F;
    s.vel_ned = Eigen::Vector3f(15.0F, 0.0F, i > 20 ? -2.0F : 0.0F);
    s.pos_ned += s.vel_ned * 0.02F;
    s.airspeed_ias = s.airspeed_tas = 15.0F;
    s.q_nb = Eigen::Quaternionf(Eigen::AngleAxisf(0.05F, Eigen::Vector3f::UnitY()));
    pc.update(s, 0.02F);
    if (i == 2000) pc.command_rtl(s);
  }
  s.pos_ned.x() = std::numeric_limits<float>::quiet_NaN();
  pc.update(s, 0.02F);  // the rejection path too
  EXPECT_EQ(end(), 0);
  EXPECT_EQ(pc.status().invalid_input_count, 1U);
}

TEST_F(NoAllocation, ParameterLoading) {
  fc::ParamStore store(fc::kPositionParams);
  begin();
  const auto r = fc::position_config(store);  // missing airspeeds: the error path
  EXPECT_EQ(end(), 0);
  EXPECT_FALSE(r.ok());
}

}  // namespace
