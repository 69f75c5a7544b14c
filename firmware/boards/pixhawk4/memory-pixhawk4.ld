/* SPDX-License-Identifier: MIT */
/* Pixhawk 4 (FMUv5, STM32F765IIK6) behind the PX4 bootloader (PX4 v1.10 fmu-v5 script.ld):
 * the bootloader owns the first 32 KiB of the 2 MiB flash, the app starts at 0x08008000. */
MEMORY
{
  FLASH  (rx)  : ORIGIN = 0x08008000, LENGTH = 2016K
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
