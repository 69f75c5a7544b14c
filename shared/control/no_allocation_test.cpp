// SPDX-License-Identifier: MIT
// Proves that no update() of the control core allocates: Eigen's run-time malloc check is switched
// off around the calls (EIGEN_RUNTIME_NO_MALLOC is defined for host builds), the global
// operator new/delete are replaced by counting versions, and (glibc, not under ASan) malloc itself
// is counted too: Eigen allocates with malloc, and its run-time check is an eigen_assert that
// NDEBUG builds compile out.
// The counting allocator is shared/core/testing/allocation_counter.hpp.
#include <gtest/gtest.h>

#include "shared/core/testing/allocation_counter.hpp"

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "shared/control/attitude_controller.hpp"
#include "shared/control/attitude_params.hpp"
#include "shared/control/euler.hpp"
#include "shared/control/mixer.hpp"
#include "shared/control/mixer_params.hpp"
#include "shared/control/pwm_mapper.hpp"

namespace {

using fc::testing::NoAllocationScope;

TEST(NoAllocation, CounterSeesAllocations) {
  // The detector itself must be able to fail.
  // (A direct operator call: compilers may elide a new-expression paired with its delete.)
  NoAllocationScope scope;
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(scope.operator_new_calls(), 1U);
}

TEST(NoAllocation, MallocCounterSeesEigenDynamicMatrices) {
  if (!fc::testing::kCountsMalloc) GTEST_SKIP() << "malloc counting needs glibc without ASan";
  const NoAllocationScope counting_only;  // Eigen's check is off only for the scope below
  Eigen::internal::set_is_malloc_allowed(true);
  Eigen::MatrixXf m(4, 4);  // the kind of allocation the flight code must never make
  m.setZero();
  EXPECT_GE(counting_only.malloc_calls(), 1U);
}

TEST(NoAllocation, AttitudeControllerStages) {
  fc::AttitudeController ctl;
  fc::AttitudeSetpoint sp;
  sp.roll_rad = 0.3F;
  sp.pitch_rad = 0.05F;
  sp.throttle = 0.6F;
  fc::VehicleState state;
  state.q_nb = Eigen::Quaternionf(Eigen::AngleAxisf(0.1F, Eigen::Vector3f::UnitX()));
  state.airspeed_ias = 14.0F;
  state.airspeed_valid = true;
  state.landed = false;
  NoAllocationScope scope;
  float sink = 0.0F;
  for (int k = 0; k < 500; ++k) {
    const fc::AttitudeMeasurement m = fc::attitude_measurement(state);
    const fc::AngleLoopOutput a = ctl.angle_step(sp, m, {0.01F, -0.01F});
    const fc::RateLoopOutput r = ctl.rate_step(a.body_rate_sp, sp, m, 0.004F);
    fc::ControlDemand mixed = r.pid;
    mixed.roll = 0.5F * r.pid.roll + 0.001F;  // alpha * PID + u_omega
    sink += ctl.finalize(mixed, a.airspeed).roll;
    sink += ctl.update(sp, m, 0.004F).pitch;
    state.rates_b.x() += 0.001F;
  }
  EXPECT_EQ(scope.operator_new_calls(), 0U);
  EXPECT_EQ(scope.malloc_calls(), 0U);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(NoAllocation, MixerAndPwm) {
  fc::Mixer mixer;
  fc::PwmMapper pwm;
  NoAllocationScope scope;
  unsigned sum = 0;
  for (int k = 0; k < 500; ++k) {
    const float v = static_cast<float>(k % 200) / 100.0F - 1.0F;
    const fc::ActuatorCommands c = mixer.mix({v, -v, 0.5F * v, 0.5F + 0.5F * v});
    sum += pwm.map(c, k % 2 == 0).pulse_us[0];
    sum += pwm.disarmed().pulse_us[3];
  }
  EXPECT_EQ(scope.operator_new_calls(), 0U);
  EXPECT_EQ(scope.malloc_calls(), 0U);
  EXPECT_GT(sum, 0U);
}

TEST(NoAllocation, ParameterLoaders) {
  static constexpr auto kTable =
      fc::join_param_tables(fc::kAttitudeParams, fc::kAttitudeModeParams, fc::kMixerParams);
  const fc::ParamStore store(kTable);
  NoAllocationScope scope;
  const fc::AttitudeConfigResult a = fc::attitude_config(store);
  const fc::MixerParamsResult m = fc::mixer_config(store);
  EXPECT_EQ(scope.operator_new_calls(), 0U);
  EXPECT_EQ(scope.malloc_calls(), 0U);
  EXPECT_EQ(a.error, fc::AttitudeConfigError::None);
  EXPECT_EQ(m.error, fc::MixerConfigError::None);
}

}  // namespace
