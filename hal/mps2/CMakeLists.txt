# SPDX-License-Identifier: MIT
# QEMU mps2-an500 backend: CMSDK UART, SysTick clock, CMSDK timer instruction counter, semihosting
# console, CMSDK watchdog.
if(NOT FC_BOARD STREQUAL "qemu-m7")
  return()
endif()
add_library(hal_mps2 STATIC cmsdk_uart.cpp semihosting.cpp)
target_link_libraries(hal_mps2 PUBLIC hal_cortex_m7 PRIVATE fc_warnings)
