# SPDX-License-Identifier: MIT
# QEMU mps2-an500 backend: CMSDK UART, SysTick clock, CMSDK timer instruction counter, semihosting
# console, CMSDK watchdog.
if(FC_HOST)
  return()
endif()
# Declared in every Arm build, built only when a board links it.
add_library(hal_mps2 STATIC EXCLUDE_FROM_ALL cmsdk_uart.cpp semihosting.cpp)
target_link_libraries(hal_mps2 PUBLIC hal_cortex_m7 PRIVATE fc_warnings)
