/* SPDX-License-Identifier: MIT */
/* Section layout shared by every Cortex-M7 board. The board's memory-<board>.ld defines MEMORY and
 * these aliases, then includes this file:
 *   REGION_TEXT   code, constants, load images of initialised data
 *   REGION_FAST   DTCM: the stack guard and the main stack at its bottom (an overflow faults in the
 *                 guard instead of corrupting data), the fault stack, then .data and .bss;
 *                 uncached, so DMA buffers live here too
 *   REGION_RAM    SRAM1: large buffers placed with FW_SRAM_BSS (zeroed at start-up)
 *   REGION_NOINIT SRAM2: survives a reset (crash dump); never initialised by start-up
 * and __stack_size. There is no heap: _sbrk always fails. */

ENTRY(Reset_Handler)

/* The same on every board: an MPU region is a power of two of at least 32 bytes, aligned to its size;
 * 256 bytes hold the largest exception frame (104 bytes with the FP state) with room to spare. */
__stack_guard_size = 256;
__fault_stack_size = 1K;

SECTIONS
{
  .text : ALIGN(4)
  {
    __vectors_start = .;
    KEEP(*(.vectors))
    /* PX4 bootloader: an 8-byte signature right after the (32-byte aligned) vectors tells it to
     * wait BOOTLOADER_DELAY before booting the app (bytes ff ec c2 92 5d 7d 05 c5). */
    . = ALIGN(32);
    _bootdelay_signature = .;
    LONG(0x92c2ecff)
    LONG(0xc5057d5d)
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __fw_self_tests_start = .;
    KEEP(*(.fw_self_tests))
    __fw_self_tests_end = .;
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > REGION_TEXT

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > REGION_TEXT

  /* The main stack grows down towards the guard, a no-access MPU region (startup.hpp): an overflow
   * faults there (MemManage) instead of writing over anything. Below the guard is no RAM. */
  .stack (NOLOAD) : ALIGN(__stack_guard_size)
  {
    __stack_guard_start = .;
    . += __stack_guard_size;
    __stack_bottom = .;
    . += __stack_size;
    . = ALIGN(8);
    __stack_top = .;
  } > REGION_FAST

  /* The fault handlers switch to this stack first: the main stack may be the one that overflowed. */
  .fault_stack (NOLOAD) : ALIGN(8)
  {
    __fault_stack_bottom = .;
    . += __fault_stack_size;
    __fault_stack_top = .;
  } > REGION_FAST

  .data : ALIGN(4)
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > REGION_FAST AT > REGION_TEXT
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4)
  {
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > REGION_FAST

  .sram_bss (NOLOAD) : ALIGN(32)
  {
    __sram_bss_start = .;
    *(.sram_bss .sram_bss.*)
    . = ALIGN(4);
    __sram_bss_end = .;
  } > REGION_RAM

  .noinit (NOLOAD) : ALIGN(8)
  {
    *(.noinit .noinit.*)
  } > REGION_NOINIT

  __text_end = LOADADDR(.data) + SIZEOF(.data);
  /* Where a stacked exception frame may end (fault handlers check before reading it). */
  __fw_ram_end = ORIGIN(REGION_NOINIT) + LENGTH(REGION_NOINIT);

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }

  .comment 0 : { *(.comment) }
  .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
}

ASSERT(__stack_top <= ORIGIN(REGION_FAST) + LENGTH(REGION_FAST), "stack does not fit in DTCM")
ASSERT(__stack_guard_start == ORIGIN(REGION_FAST), "the stack guard must be at the bottom of DTCM")
ASSERT(__stack_guard_start % __stack_guard_size == 0, "the stack guard must be aligned to its size")
