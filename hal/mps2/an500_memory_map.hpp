// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

/// QEMU 7.2 `mps2-an500` (AN500 FPGA image, Cortex-M7): the addresses and clocks we use.
namespace hal::mps2::an500 {

inline constexpr std::uintptr_t kZbtSsram1 = 0x0000'0000;   ///< 4 MiB, code (our "flash")
inline constexpr std::uintptr_t kZbtSsram23 = 0x2000'0000;  ///< 4 MiB, data
inline constexpr std::uintptr_t kTimer0 = 0x4000'0000;      ///< CMSDK APB timer 0 (cost counter)
inline constexpr std::uintptr_t kUart0 = 0x4000'4000;       ///< CMSDK APB UART 0
inline constexpr std::uintptr_t kUart1 = 0x4000'5000;
/// CMSDK APB watchdog, clocked at kCpuClockHz; QEMU wires its interrupt to the NMI.
inline constexpr std::uintptr_t kWatchdog = 0x4000'8000;
/// Processor clock that QEMU feeds SysTick (CLKSOURCE = 1) and the APB timers with. Under
/// `-icount shift=0` one
/// instruction takes 1 ns of virtual time, so one SysTick count is kNsPerTick instructions.
inline constexpr std::uint32_t kCpuClockHz = 25'000'000;
inline constexpr std::uint32_t kNsPerTick = 1'000'000'000U / kCpuClockHz;
inline constexpr unsigned kIrqCount = 32;
inline constexpr unsigned kUart0RxIrq = 0;
inline constexpr unsigned kUart0TxIrq = 1;

}  // namespace hal::mps2::an500
