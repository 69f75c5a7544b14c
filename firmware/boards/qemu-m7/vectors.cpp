// SPDX-License-Identifier: MIT
// mps2-an500 vector table and reset entry.
#include <array>
#include <cstdint>

#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/common/startup.hpp"
#include "hal/mps2/an500_memory_map.hpp"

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
}

namespace {

struct VectorTable {
  std::uint32_t* initial_sp;
  std::array<Handler, 15> exceptions;  // 1 Reset .. 15 SysTick
  std::array<Handler, hal::mps2::an500::kIrqCount> irqs;
};

constexpr std::array<Handler, hal::mps2::an500::kIrqCount> all_default() {
  std::array<Handler, hal::mps2::an500::kIrqCount> a{};
  for (auto& h : a) h = Default_Handler;
  return a;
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
    all_default()};

extern "C" void Reset_Handler() {
  // QEMU ignores cache enables, but the same sequence as on the F7 runs here, so it is tested.
  fw::startup<fw::StartupPolicy{.enable_dcache = true}>(&fw::app_main, &fw_board_exit);
}
