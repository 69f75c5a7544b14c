// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include "firmware/boards/common/board.hpp"
#include "firmware/boards/common/watchdog_timeout.hpp"
#include "hal/mps2/cmsdk_timer_counter.hpp"
#include "hal/mps2/cmsdk_uart.hpp"
#include "hal/mps2/cmsdk_watchdog.hpp"
#include "hal/mps2/recording_pwm.hpp"
#include "hal/mps2/semihosting_console.hpp"
#include "hal/mps2/systick_clock.hpp"
#include "hal/reset_cause.hpp"

namespace fw {

/// QEMU mps2-an500: SysTick clock, CMSDK timer 0 as instruction counter, semihosting console, CMSDK
/// UART0 for MAVLink (QEMU's first -serial), PWM recorded in memory, the CMSDK watchdog. QEMU keeps
/// no reset cause in any register, so the board keeps one in no-init RAM (mps2_board.cpp). Options
/// come from QEMU's -append:
///   loops=N          stop the main loop after N ticks and exit (tests); default: run forever
///   uart_expect=S    (self-test) bytes S arrive on UART0 and are echoed back as "echo:S"
class Mps2An500Board {
 public:
  static constexpr const char* kName = "mps2-an500";
  static constexpr const char* kCostUnit = "instructions";  ///< cycles(): QEMU -icount shift=0

  using Watchdog = hal::mps2::CmsdkWatchdog<kWatchdogTimeoutUs>;

  /// Starts SysTick and the UART, reads the command line, prints the reset cause. Once, from
  /// app_main.
  Mps2An500Board();

  hal::mps2::SysTickClock& clock() { return clock_instance(); }
  /// Instructions (QEMU -icount), a single-load read: the perf counters' cost reader.
  const hal::mps2::CmsdkTimerCounter& cycles() const { return kCostCounter; }
  hal::mps2::SemihostingConsole& console() { return console_; }
  hal::mps2::CmsdkUart& telemetry() { return uart0_; }
  hal::mps2::RecordingPwm& pwm() { return pwm_; }
  /// The flight image starts it before its main loop (the self-test does not: it never kicks).
  void start_watchdog() { watchdog_.start(); }
  void kick_watchdog() { watchdog_.kick(); }
  /// Why this boot happened (read once by the constructor).
  hal::ResetCause reset_cause() const { return reset_cause_; }
  void idle_until_us(std::uint64_t t_us);
  bool keep_running(std::uint64_t loops) const { return loops < max_loops_; }

  /// CMSDK timer 0, started by the constructor.
  static constexpr hal::mps2::CmsdkTimerCounter kCostCounter{hal::mps2::an500::kTimer0};
  /// The one SysTick the interrupt handler advances.
  static hal::mps2::SysTickClock& clock_instance();
  /// The board constructed by app_main (null before), for self-test checks.
  static Mps2An500Board* active() { return active_; }
  /// Value of `key=value` in QEMU's -append string, empty when absent.
  std::string_view option(std::string_view key) const;

 private:
  hal::mps2::SemihostingConsole console_;
  hal::mps2::CmsdkUart uart0_;
  hal::mps2::RecordingPwm pwm_;
  Watchdog watchdog_;
  hal::ResetCause reset_cause_ = hal::ResetCause::Unknown;
  std::uint64_t max_loops_ = std::numeric_limits<std::uint64_t>::max();
  std::array<char, 256> cmdline_{};
  std::size_t cmdline_length_ = 0;
  static inline Mps2An500Board* active_ = nullptr;
};
static_assert(Board<Mps2An500Board>);

}  // namespace fw
