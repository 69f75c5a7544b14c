/* SPDX-License-Identifier: MIT */
/* Section layout shared by every Cortex-M7 board. The board's memory-<board>.ld defines MEMORY and
 * these aliases, then includes this file:
 *   REGION_TEXT   code, constants, load images of initialised data
 *   REGION_FAST   DTCM: main stack at its bottom (an overflow faults below 0x20000000 instead of
 *                 corrupting data), then .data and .bss; uncached, so DMA buffers live here too
 *   REGION_RAM    SRAM1: large buffers placed with FW_SRAM_BSS (zeroed at start-up)
 *   REGION_NOINIT SRAM2: survives a reset (crash dump); never initialised by start-up
 * and __stack_size. There is no heap: _sbrk always fails. */

ENTRY(Reset_Handler)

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

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_bottom = .;
    . += __stack_size;
    . = ALIGN(8);
    __stack_top = .;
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
  /* Where a stacked exception frame may be (fault handlers check before reading it). */
  __fw_ram_start = ORIGIN(REGION_FAST);
  __fw_ram_end = ORIGIN(REGION_NOINIT) + LENGTH(REGION_NOINIT);

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }

  .comment 0 : { *(.comment) }
  .ARM.attributes 0 : { KEEP(*(.ARM.attributes)) }
}

ASSERT(__stack_top <= ORIGIN(REGION_FAST) + LENGTH(REGION_FAST), "stack does not fit in DTCM")
