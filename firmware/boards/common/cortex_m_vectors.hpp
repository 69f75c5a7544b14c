// SPDX-License-Identifier: MIT
// The ARMv7-M part of a vector table (entries 0..15: initial SP and the system exceptions), the
// same on every Cortex-M7 board; a board's vectors.cpp appends only its own IRQ entries.
#pragma once
#include <array>
#include <cstdint>

// Reset_Handler: the board's vectors.cpp; the fault entries: fault_entry.cpp; SysTick_Handler: the
// board's clock.
extern "C" {
void Reset_Handler();
void NMI_Handler();
void HardFault_Handler();
void MemManage_Handler();
void BusFault_Handler();
void UsageFault_Handler();
void Default_Handler();
void SysTick_Handler();
}

namespace fw {

using Handler = void (*)();

/// Entries 0..15; the board's IRQ array follows directly (no padding: both are 4-byte aligned).
struct SystemVectors {
  std::uint32_t* initial_sp;
  std::array<Handler, 15> exceptions;  // 1 Reset .. 15 SysTick
};
static_assert(sizeof(SystemVectors) == 4U * 16U);

/// Handlers of the system exceptions. The defaults are what every board uses; a board that needs
/// its own (say PendSV for a scheduler) overrides that one member.
struct SystemHandlers {
  Handler reset = Reset_Handler;
  Handler nmi = NMI_Handler;
  Handler hard_fault = HardFault_Handler;
  Handler mem_manage = MemManage_Handler;
  Handler bus_fault = BusFault_Handler;
  Handler usage_fault = UsageFault_Handler;
  Handler svcall = Default_Handler;  // no SVC in use: a stray one is a fault
  Handler debug_monitor = Default_Handler;
  Handler pendsv = Default_Handler;
  Handler systick = SysTick_Handler;
};

/// Builds entries 0..15 (ARMv7-M ARM B1.5.2); the reserved slots stay null.
constexpr SystemVectors system_vectors(std::uint32_t* initial_sp, const SystemHandlers& h = {}) {
  return {initial_sp,
          {h.reset, h.nmi, h.hard_fault, h.mem_manage, h.bus_fault, h.usage_fault,  // 1..6
           nullptr, nullptr, nullptr, nullptr,  // 7..10 reserved
           h.svcall,                            // 11
           h.debug_monitor,                     // 12
           nullptr,                             // 13 reserved
           h.pendsv,                            // 14
           h.systick}};                         // 15
}

}  // namespace fw
