// SPDX-License-Identifier: MIT
// STM32F765 vector table (16 core exceptions + 110 interrupts, RM0410 table 40) and reset entry.
// The PX4 bootloader jumps here through the table at 0x08008000 (initial SP, then Reset_Handler).
#include <array>
#include <cstdint>

#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/cortex_m_vectors.hpp"
#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/startup.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/pixhawk4/pixhawk4_pins.hpp"

extern "C" {
void USART3_IRQHandler();
void UART7_IRQHandler();
}

namespace {

using IrqTable = std::array<fw::Handler, fw::pixhawk4::kIrqCount>;

struct VectorTable {
  fw::SystemVectors system;  // 0 initial SP, 1 Reset .. 15 SysTick
  IrqTable irqs;
};
static_assert(sizeof(VectorTable) == 4U * (16U + 110U));

constexpr IrqTable irq_table() {
  IrqTable t{};
  // An unexpected interrupt is a fault (FaultKind::UnexpectedIrq).
  for (auto& h : t) h = Default_Handler;
  t[fw::pixhawk4::kUsart3Irq] = USART3_IRQHandler;
  t[fw::pixhawk4::kUart7Irq] = UART7_IRQHandler;
  return t;
}

}  // namespace

// constinit: the table is read by the core before any start-up code runs, so it must never need
// dynamic initialisation.
[[gnu::used, gnu::section(".vectors")]] constinit const VectorTable g_vectors{
    fw::system_vectors(__stack_top), irq_table()};

extern "C" void Reset_Handler() {
  fw::startup<fw::StartupPolicy{.enable_dcache = true}>(&fw::app_main, &fw_board_exit);
}
