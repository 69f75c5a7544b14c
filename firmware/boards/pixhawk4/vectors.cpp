// SPDX-License-Identifier: MIT
// STM32F765 vector table (16 core exceptions + 110 interrupts, RM0410 table 40) and reset entry.
// The PX4 bootloader jumps here through the table at 0x08008000 (initial SP, then Reset_Handler).
#include <array>
#include <cstdint>

#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/startup.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/pixhawk4/pixhawk4_pins.hpp"

using Handler = void (*)();

extern "C" {
void Reset_Handler();
void NMI_Handler();
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
void Default_Handler();
void SysTick_Handler();
void USART3_IRQHandler();
void UART7_IRQHandler();
}

namespace {

using IrqTable = std::array<Handler, fw::pixhawk4::kIrqCount>;

struct VectorTable {
  std::uint32_t* initial_sp;
  std::array<Handler, 15> exceptions;  // 1 Reset .. 15 SysTick
  IrqTable irqs;
};
static_assert(sizeof(VectorTable) == 4U * (16U + 110U));

constexpr IrqTable irq_table() {
  IrqTable t{};
  for (auto& h : t) h = Default_Handler;  // an unexpected interrupt is a fault (FaultKind::UnexpectedIrq)
  t[fw::pixhawk4::kUsart3Irq] = USART3_IRQHandler;
  t[fw::pixhawk4::kUart7Irq] = UART7_IRQHandler;
  return t;
}

}  // namespace

[[gnu::used, gnu::section(".vectors")]] const VectorTable g_vectors{
    __stack_top,
    {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler, BusFault_Handler, UsageFault_Handler,
     nullptr, nullptr, nullptr, nullptr,  // reserved
     Default_Handler,                     // SVCall
     Default_Handler,                     // DebugMonitor
     nullptr,                             // reserved
     Default_Handler,                     // PendSV
     SysTick_Handler},
    irq_table()};

extern "C" void Reset_Handler() {
  fw::startup<fw::StartupPolicy{.enable_dcache = true}>(&fw::app_main, &fw_board_exit);
}
