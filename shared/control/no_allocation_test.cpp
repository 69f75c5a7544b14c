// SPDX-License-Identifier: MIT
// Proves that no update() of the control core allocates: Eigen's run-time malloc check is switched
// off around the calls (EIGEN_RUNTIME_NO_MALLOC is defined for host builds), the global
// operator new/delete are replaced by counting versions, and (glibc, not under ASan) malloc itself
// is counted too: Eigen allocates with malloc, and its run-time check is an eigen_assert that
// NDEBUG builds compile out.
// Other modules add their update() calls as further TESTs here (or copy the counting allocator).
#include <gtest/gtest.h>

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
std::atomic<std::size_t> g_allocations{0};
std::atomic<std::size_t> g_mallocs{0};
}  // namespace

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define FC_COUNT_MALLOC 1
// The executable's definitions take precedence over libc's; glibc exports the real allocator.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  ++g_mallocs;
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  ++g_mallocs;
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  ++g_mallocs;
  return __libc_realloc(p, n);
}
}
#else
#define FC_COUNT_MALLOC 0
#endif

namespace {
// Out of line so that gcc does not pair an inlined free() with a new-expression and warn.
[[gnu::noinline]] void* counted_alloc(std::size_t size) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void release(void* p) noexcept {
  std::free(p);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted_alloc(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_alloc(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_alloc(size);
}
void operator delete(void* p) noexcept {
  release(p);
}
void operator delete[](void* p) noexcept {
  release(p);
}
void operator delete(void* p, std::size_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  release(p);
}

namespace {

/// Counts operator new calls and forbids Eigen heap use while alive.
class NoAllocationScope {
 public:
  NoAllocationScope() : start_(g_allocations.load()), start_malloc_(g_mallocs.load()) {
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~NoAllocationScope() { Eigen::internal::set_is_malloc_allowed(true); }
  NoAllocationScope(const NoAllocationScope&) = delete;
  NoAllocationScope& operator=(const NoAllocationScope&) = delete;
  std::size_t allocations() const { return g_allocations.load() - start_; }
  std::size_t mallocs() const { return g_mallocs.load() - start_malloc_; }

 private:
  std::size_t start_;
  std::size_t start_malloc_;
};

TEST(NoAllocation, CounterSeesAllocations) {
  // The detector itself must be able to fail.
  // (A direct operator call: compilers may elide a new-expression paired with its delete.)
  NoAllocationScope scope;
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(scope.allocations(), 1U);
}

TEST(NoAllocation, MallocCounterSeesEigenDynamicMatrices) {
  if (!FC_COUNT_MALLOC) GTEST_SKIP() << "malloc counting needs glibc without ASan";
  const std::size_t before = g_mallocs.load();
  Eigen::MatrixXf m(4, 4);  // the kind of allocation the flight code must never make
  m.setZero();
  EXPECT_GE(g_mallocs.load() - before, 1U);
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
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_EQ(scope.mallocs(), 0U);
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
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_EQ(scope.mallocs(), 0U);
  EXPECT_GT(sum, 0U);
}

TEST(NoAllocation, ParameterLoaders) {
  static constexpr auto kTable =
      fc::join_param_tables(fc::kAttitudeParams, fc::kAttitudeModeParams, fc::kMixerParams);
  const fc::ParamStore store(kTable);
  NoAllocationScope scope;
  const fc::AttitudeConfigResult a = fc::attitude_config(store);
  const fc::MixerParamsResult m = fc::mixer_config(store);
  EXPECT_EQ(scope.allocations(), 0U);
  EXPECT_EQ(scope.mallocs(), 0U);
  EXPECT_EQ(a.error, fc::AttitudeConfigError::None);
  EXPECT_EQ(m.error, fc::MixerConfigError::None);
}

}  // namespace
