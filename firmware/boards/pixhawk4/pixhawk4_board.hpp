// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/boards/common/board.hpp"
#include "firmware/boards/common/fault.hpp"
#include "firmware/boards/common/watchdog_timeout.hpp"
#include "firmware/boards/pixhawk4/pixhawk4_pins.hpp"
#include "hal/cortex_m7/dwt_cycle_counter.hpp"
#include "hal/stm32f7/aux_pwm.hpp"
#include "hal/stm32f7/independent_watchdog.hpp"
#include "hal/stm32f7/systick_clock.hpp"
#include "hal/stm32f7/usart_port.hpp"
#include "shared/control/mixer_config.hpp"

namespace fw {

using ConsolePort = hal::stm32f7::UsartPort<pixhawk4::kConsoleUart, 64, 1024>;
using Telem2Port = hal::stm32f7::UsartPort<pixhawk4::kTelem2Uart, 1024, 1024>;
static_assert(hal::SerialPort<Telem2Port> && hal::Console<ConsolePort>);
using SysTickClock = hal::stm32f7::SysTickClock<pixhawk4::kClockTree>;
static_assert(hal::Clock<SysTickClock>);
static_assert(pixhawk4::kAuxOutputCount == fc::kAuxChannels &&
                  pixhawk4::kAuxOutputCount == hal::stm32f7::AuxPwm::kChannels,
              "every AUX output has its PWM_AUX_* parameters and a timer channel");

/// Pixhawk 4 (FMUv5): 216 MHz, SysTick clock, DWT cycles, UART7 console, TELEM2 (USART3) for
/// MAVLink, AUX1-8 PWM, IWDG. The drivers are static objects (their interrupt handlers need them);
/// the board is the one way the application reaches them.
class Pixhawk4Board {
 public:
  static constexpr const char* kName = "pixhawk4";
  static constexpr const char* kCostUnit = "cycles";  ///< cycles(): DWT CYCCNT at 216 MHz

  using Watchdog = hal::stm32f7::IndependentWatchdog<kWatchdogTimeoutUs / 1000U>;

  /// Clocks, SysTick, DWT, UARTs, PWM at PWM_AUX_RATE's default; prints the reset cause and the
  /// crash dump a previous fault left in SRAM2, if any.
  Pixhawk4Board();

  SysTickClock& clock();
  hal::cm7::DwtCycleCounter& cycles() { return cycles_; }
  ConsolePort& console();
  Telem2Port& telemetry();
  hal::stm32f7::AuxPwm& pwm();
  /// main.cpp starts it just before the main loop, which kicks it every period.
  void start_watchdog() { watchdog_.start(); }
  void kick_watchdog() { watchdog_.kick(); }
  void idle_until_us(std::uint64_t t_us);
  bool keep_running(std::uint64_t /*loops*/) const { return true; }

  hal::stm32f7::ClockError clock_error() const { return clock_error_; }

 private:
  hal::stm32f7::ClockError clock_error_ = hal::stm32f7::ClockError::None;
  hal::cm7::DwtCycleCounter cycles_;
  Watchdog watchdog_;
};
static_assert(Board<Pixhawk4Board>);

}  // namespace fw
