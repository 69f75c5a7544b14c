# SPDX-License-Identifier: MIT
# Cortex-M7 with the double-precision FPU (STM32F765 and QEMU's mps2-an500).
set(FC_CPU_FLAGS -mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard)
# FPv5 has VMAXNM / VMINNM: fc::fast_max / fast_min / fast_clamp use them
# (shared/core/fast_min_max.hpp).
set(FC_CPU_DEFINITIONS FC_FPU_MAXNM=1)
