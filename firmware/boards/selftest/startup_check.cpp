// SPDX-License-Identifier: MIT
// Checks that the reset sequence did what firmware/boards/common/startup.hpp promises.
#include <cstdint>

#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/self_test.hpp"
#include "firmware/boards/common/stack_guard.hpp"
#include "firmware/boards/common/stack_watermark.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/cortex_m7/mpu.hpp"

namespace {
// One initialised and one zero-initialised object: start-up must have copied / cleared them.
volatile std::uint32_t g_initialised = 0x1234'5678U;
volatile std::uint32_t g_zeroed;
}  // namespace

FW_SELF_TEST(startup_copies_data_and_clears_bss) {
  t.check(g_initialised == 0x1234'5678U, ".data copied from its load address");
  t.check(g_zeroed == 0U, ".bss zeroed");
}

FW_SELF_TEST(startup_enables_fpu_and_traps) {
  using namespace hal::cm7;
  t.check(CPACR::get<cpacr::CP10>() == 0b11U && CPACR::get<cpacr::CP11>() == 0b11U,
          "CPACR CP10/CP11 full access");
  t.check(VTOR::read() == reinterpret_cast<std::uintptr_t>(__vectors_start),
          "VTOR points at our vector table");
  t.check(CCR::test<ccr::DIV_0_TRP>(), "CCR.DIV_0_TRP set");
  t.check(SHCSR::test<shcsr::USGFAULTENA>() && SHCSR::test<shcsr::BUSFAULTENA>() &&
              SHCSR::test<shcsr::MEMFAULTENA>(),
          "UsageFault, BusFault and MemManage enabled");
  // Hard-float arithmetic works (it would have faulted with the FPU off): 1.5 * 2.25 = 3.375.
  volatile float a = 1.5F;
  volatile float b = 2.25F;
  t.check(a * b == 3.375F, "single-precision multiply");
}

FW_SELF_TEST(stack_is_in_dtcm) {
  volatile std::uint32_t local = 0;
  const auto sp = reinterpret_cast<std::uintptr_t>(&local);
  t.check(sp >= reinterpret_cast<std::uintptr_t>(__stack_bottom) &&
              sp < reinterpret_cast<std::uintptr_t>(__stack_top),
          "a local variable lives in the reserved stack");
}

FW_SELF_TEST(no_heap) {
  t.check(fw::heap_requests() == 0U, "nothing asked for heap memory");
}

FW_SELF_TEST(stack_watermark_sees_use) {
  // A 1 KiB local array written through volatile: the high-water mark must reach at least that far.
  const std::uint32_t before = fw::stack_used_bytes();
  volatile std::uint8_t buffer[1024];
  for (auto& b : buffer) b = 0xA5;
  const std::uint32_t after = fw::stack_used_bytes();
  t.check(after >= 1024U && after >= before, "a 1 KiB local shows in the high-water mark");
  t.check(after < fw::stack_reserved_bytes(), "stack use below the reservation");
}

FW_SELF_TEST(stack_guard_is_an_mpu_region) {
  namespace mpu = hal::cm7::mpu;
  const auto guard = reinterpret_cast<std::uintptr_t>(__stack_guard_start);
  const auto bottom = reinterpret_cast<std::uintptr_t>(__stack_bottom);
  t.check(guard == fw::kDtcmOrigin && bottom - guard == fw::kStackGuardBytes,
          "the linker's guard is kStackGuardBytes at the bottom of DTCM");
  t.check(mpu::TYPE::get<mpu::type::DREGION>() > fw::kStackGuardMpuRegion, "the core has an MPU");
  t.check(mpu::CTRL::read() == (mpu::ctrl::PRIVDEFENA::kMask | mpu::ctrl::ENABLE::kMask),
          "MPU on with the privileged default map, off in HardFault/NMI");
  mpu::RNR::write(fw::kStackGuardMpuRegion);
  t.check(
      (mpu::RBAR::read() & ~0x1FU) == guard && mpu::RASR::read() == fw::stack_guard_region().rasr,
      "the guard region reads back: no access, execute never, 256 bytes");
  const auto sp = reinterpret_cast<std::uintptr_t>(&guard);
  t.check(sp >= bottom + 1024U, "the self-test runs well above the guard");
}
