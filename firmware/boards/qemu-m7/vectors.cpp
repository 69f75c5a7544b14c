// SPDX-License-Identifier: MIT
// mps2-an500 vector table and reset entry.
#include <array>
#include <cstdint>

#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/cortex_m_vectors.hpp"
#include "firmware/boards/common/linker_symbols.hpp"
#include "firmware/boards/common/startup.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "hal/mps2/an500_memory_map.hpp"

namespace {

using IrqTable = std::array<fw::Handler, hal::mps2::an500::kIrqCount>;

struct VectorTable {
  fw::SystemVectors system;  // 0 initial SP, 1 Reset .. 15 SysTick
  IrqTable irqs;
};
static_assert(sizeof(VectorTable) == 4U * (16U + hal::mps2::an500::kIrqCount));

constexpr IrqTable all_default() {
  IrqTable a{};
  for (auto& h : a) h = Default_Handler;
  return a;
}

}  // namespace

// constinit: the table is read by the core before any start-up code runs, so it must never need
// dynamic initialisation.
[[gnu::used, gnu::section(".vectors")]] constinit const VectorTable g_vectors{
    fw::system_vectors(__stack_top), all_default()};

extern "C" void Reset_Handler() {
  // QEMU ignores cache enables, but the same sequence as on the F7 runs here, so it is tested.
  fw::startup<fw::StartupPolicy{.enable_dcache = true}>(&fw::app_main, &fw_board_exit);
}
