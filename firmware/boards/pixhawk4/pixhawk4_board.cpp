// SPDX-License-Identifier: MIT
#include "firmware/boards/pixhawk4/pixhawk4_board.hpp"

#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/pixhawk4/pixhawk4_pins.hpp"
#include "firmware/text/text_buffer.hpp"
#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/stm32f7/rcc.hpp"

namespace fw {
namespace {

// NVIC priority byte (upper 4 bits implemented). SysTick keeps its reset priority 0, the highest,
// so the clock never lags; the UARTs come next.
constexpr std::uint8_t kUartIrqPriority = 0x40;

constinit SysTickClock g_systick;
constinit ConsolePort g_console;
constinit Telem2Port g_telem2;
constinit hal::stm32f7::AuxPwm g_aux_pwm{pixhawk4::kPwmTimers, pixhawk4::kAuxChannels};

// Survives the reset that follows a fault (SRAM2 is not initialised by start-up). The union keeps
// the compiler from emitting an initialiser: its contents are whatever the last fault left.
union NoInitCrashDump {
  constexpr NoInitCrashDump() {}
  CrashDump dump;
};
FW_NOINIT NoInitCrashDump g_noinit;
CrashDump& g_crash_dump = g_noinit.dump;

// Fallback when the PLL does not come up: everything stays on the 16 MHz HSI (prescalers /1).
constexpr std::uint32_t kHsiHz = 16'000'000;
constexpr std::uint32_t kConsoleBrrOnHsi = hal::stm32f7::usart::brr<kHsiHz, 57'600>();
constexpr std::uint32_t kTelem2BrrOnHsi = hal::stm32f7::usart::brr<kHsiHz, 115'200>();

void report_reset_cause(ConsolePort& console) {
  const std::uint32_t csr = hal::stm32f7::rcc::CSR::read();
  const hal::ResetCause cause = hal::stm32f7::read_and_clear_reset_cause();
  TextBuffer<96> line;
  line << "pixhawk4: reset cause: " << hal::to_string(cause) << " (RCC_CSR=";
  line.hex(csr) << ")\n";
  console.write(line.view());
}

}  // namespace

Pixhawk4Board::Pixhawk4Board() {
  clock_error_ = hal::stm32f7::configure_system_clock<pixhawk4::kClockTree>();
  const bool pll = clock_error_ == hal::stm32f7::ClockError::None;
  g_systick.start();
  cycles_.start();
  g_console.start(pll ? pixhawk4::kConsoleBrr : kConsoleBrrOnHsi, kUartIrqPriority);
  g_telem2.start(pll ? pixhawk4::kTelem2Brr : kTelem2BrrOnHsi, kUartIrqPriority);
  hal::cm7::enable_irq();

  if (!pll) {
    TextBuffer<96> line;
    line << "pixhawk4: clock tree failed (error ";
    line.dec(static_cast<unsigned>(clock_error_)) << "), running on the 16 MHz HSI\n";
    g_console.write(line.view());
  }
  report_reset_cause(g_console);
  if (g_crash_dump.magic == CrashDump::kMagic) {
    TextBuffer<512> text;
    text << "pixhawk4: previous run ended in a fault: ";
    format_crash_dump(g_crash_dump, text);
    g_console.write(text.view());
    g_crash_dump.magic = 0;  // reported once; boots_with_dump keeps the count
  }

  if (!g_aux_pwm.start(pixhawk4::kPwmRateHz, pixhawk4::kPwmBootUs)) {
    g_console.write("pixhawk4: PWM rate out of 50..400 Hz\n");
  }
}

SysTickClock& Pixhawk4Board::clock() {
  return g_systick;
}
ConsolePort& Pixhawk4Board::console() {
  return g_console;
}
Telem2Port& Pixhawk4Board::telemetry() {
  return g_telem2;
}
hal::stm32f7::AuxPwm& Pixhawk4Board::pwm() {
  return g_aux_pwm;
}

void Pixhawk4Board::idle_until_us(std::uint64_t t_us) {
  while (g_systick.now_us() < t_us) hal::cm7::wait_for_interrupt();  // SysTick wakes us each ms
}

}  // namespace fw

extern "C" void SysTick_Handler() {
  fw::g_systick.on_tick();
}
extern "C" void USART3_IRQHandler() {
  fw::g_telem2.on_interrupt();
}
extern "C" void UART7_IRQHandler() {
  fw::g_console.on_interrupt();
}

extern "C" void fw_board_exit(int /*status*/) {
  // There is nobody to return to on hardware: reset (the watchdog would anyway).
  hal::cm7::system_reset();
}

extern "C" void fw_on_fault(const fw::StackedFrame* frame, std::uint32_t exc_return,
                            std::uint32_t kind) {
  // Record, then reset at once: the actuators must not stay frozen on a dead loop. The dump is
  // printed on the console by the next boot.
  const std::uint32_t boots =
      fw::g_crash_dump.magic == fw::CrashDump::kMagic ? fw::g_crash_dump.boots_with_dump : 0U;
  fw::g_crash_dump = fw::capture_crash_dump(frame, exc_return, kind);
  fw::g_crash_dump.boots_with_dump = boots + 1U;
  hal::cm7::dsb();
  hal::cm7::system_reset();
}
