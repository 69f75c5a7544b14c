/* SPDX-License-Identifier: MIT */
/* QEMU 7.2 mps2-an500 (Cortex-M7). Code in ZBT SSRAM1 at 0 (QEMU loads the ELF there and boots from
 * the vector table at 0). Data in ZBT SSRAM2/3 at 0x20000000, carved like the Pixhawk 4's DTCM /
 * SRAM1 / SRAM2 so that the same sections.ld and the same size budgets apply. */
MEMORY
{
  FLASH  (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DTCM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  SRAM1  (rwx) : ORIGIN = 0x20020000, LENGTH = 368K
  SRAM2  (rwx) : ORIGIN = 0x2007C000, LENGTH = 16K
}
REGION_ALIAS("REGION_TEXT", FLASH);
REGION_ALIAS("REGION_FAST", DTCM);
REGION_ALIAS("REGION_RAM", SRAM1);
REGION_ALIAS("REGION_NOINIT", SRAM2);
__stack_size = 16K;
INCLUDE sections.ld
