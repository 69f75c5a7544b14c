# SPDX-License-Identifier: MIT
# Cortex-M3, no FPU: used only to prove the integer-only failure code links no float helpers.
set(FC_CPU_FLAGS -mcpu=cortex-m3 -mthumb -mfloat-abi=soft)
