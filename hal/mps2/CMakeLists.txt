# SPDX-License-Identifier: MIT
# QEMU mps2-an500 backend: CMSDK UART, SysTick clock / instruction counter, semihosting console,
# CMSDK watchdog.
add_library(hal_mps2 STATIC cmsdk_uart.cpp semihosting.cpp)
target_link_libraries(hal_mps2 PUBLIC hal_interface PRIVATE fc_warnings)
