// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "hal/cortex_m7/mmio.hpp"
#include "hal/mps2/an500_memory_map.hpp"
#include "hal/watchdog.hpp"

namespace hal::mps2 {

/// CMSDK APB watchdog registers (Arm CoreLink SDK, "APB watchdog") and their timing.
namespace cmsdk_watchdog {
using mmio::Bit;
using mmio::Reg32;
inline constexpr std::uintptr_t kBase = an500::kWatchdog;
using LOAD = Reg32<kBase + 0x000>;  ///< counts to the interrupt; writing it also reloads
using CTRL = Reg32<kBase + 0x008>;
using INTCLR = Reg32<kBase + 0x00C>;  ///< any write: clear the interrupt and reload the counter
using RIS = Reg32<kBase + 0x010>;     ///< bit 0: counted down once since the last INTCLR
using LOCK = Reg32<kBase + 0xC00>;    ///< every other register ignores writes unless unlocked
namespace ctrl {
using INTEN = Bit<0>;  ///< counter and interrupt on
using RESEN = Bit<1>;  ///< reset on the second expiry
}  // namespace ctrl
inline constexpr std::uint32_t kUnlockKey = 0x1ACC'E551U;
inline constexpr std::uint32_t kLockKey = 0;  ///< anything but the unlock key

/// The watchdog interrupts at the first expiry and resets at the second, so a reset `timeout_us`
/// after the last kick needs half of it in LOAD. 0 when it cannot be represented.
constexpr std::uint32_t load_for(std::uint32_t timeout_us, std::uint32_t clock_hz) {
  const std::uint64_t counts = static_cast<std::uint64_t>(timeout_us) * clock_hz / 1'000'000U / 2U;
  return counts >= 1U && counts <= 0xFFFF'FFFFU ? static_cast<std::uint32_t>(counts) : 0U;
}
static_assert(load_for(100'000, 25'000'000) == 1'250'000);  // NMI at 50 ms, reset at 100 ms
static_assert(load_for(0, 25'000'000) == 0 && load_for(400'000'000, 25'000'000) == 0);
}  // namespace cmsdk_watchdog

/// hal::Watchdog on the CMSDK APB watchdog: the interrupt (QEMU: NMI) at TimeoutUs / 2 warns, the
/// reset follows at TimeoutUs. Kept locked between kicks so that a stray store cannot stop it; a
/// kick is therefore three stores (unlock, INTCLR, lock).
template <std::uint32_t TimeoutUs>
class CmsdkWatchdog {
  static constexpr std::uint32_t kLoad = cmsdk_watchdog::load_for(TimeoutUs, an500::kCpuClockHz);
  static_assert(kLoad != 0U, "watchdog timeout out of range (1 us .. 343 s at 25 MHz)");

 public:
  static constexpr std::uint32_t kTimeoutUs = TimeoutUs;

  void start() {
    namespace wd = cmsdk_watchdog;
    wd::LOCK::write(wd::kUnlockKey);
    wd::LOAD::write(kLoad);
    wd::INTCLR::write(1U);
    wd::CTRL::write(wd::ctrl::INTEN::kMask | wd::ctrl::RESEN::kMask);
    wd::LOCK::write(wd::kLockKey);
  }
  void kick() {
    namespace wd = cmsdk_watchdog;
    wd::LOCK::write(wd::kUnlockKey);
    wd::INTCLR::write(1U);
    wd::LOCK::write(wd::kLockKey);
  }
  /// True once the counter ran out since the last kick: the NMI is the watchdog's.
  static bool expired_once() { return (cmsdk_watchdog::RIS::read() & 1U) != 0U; }
};
static_assert(hal::Watchdog<CmsdkWatchdog<100'000>>);

}  // namespace hal::mps2
