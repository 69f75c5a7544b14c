// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

/// Symbols defined by firmware/boards/common/sections.ld. Only their addresses are meaningful.
extern "C" {
extern std::uint32_t __vectors_start[];
extern std::uint32_t __stack_top[];
extern std::uint32_t __stack_bottom[];
extern std::uint32_t __stack_guard_start[];  ///< the guard is [__stack_guard_start, __stack_bottom)
extern std::uint32_t __fault_stack_top[];
extern const std::uint32_t __data_load[];
extern std::uint32_t __data_start[];
extern std::uint32_t __data_end[];
extern std::uint32_t __bss_start[];
extern std::uint32_t __bss_end[];
extern std::uint32_t __sram_bss_start[];
extern std::uint32_t __sram_bss_end[];
extern std::uint32_t __fw_ram_end[];  ///< end of RAM (a stacked frame lies below)
using InitFunction = void (*)();
extern InitFunction __preinit_array_start[];
extern InitFunction __preinit_array_end[];
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];
}

/// Places a large zero-initialised object in SRAM1 instead of DTCM.
#define FW_SRAM_BSS [[gnu::section(".sram_bss")]]
/// Places an object in SRAM2, untouched by start-up and reset (crash dump).
#define FW_NOINIT [[gnu::section(".noinit")]]
