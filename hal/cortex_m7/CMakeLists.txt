# SPDX-License-Identifier: MIT
# The Cortex-M7 core, common to every Arm board whatever its vendor: typed MMIO, the system control
# block, SysTick, DWT, NVIC, caches, FPU and the MPU (header-only).
add_library(hal_cortex_m7 INTERFACE)
target_link_libraries(hal_cortex_m7 INTERFACE hal_interface)
