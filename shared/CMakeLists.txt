# SPDX-License-Identifier: MIT
# Portable flight code: no heap, no exceptions, no RTTI, no OS calls, no clock reads, no globals.
# Every library here builds for host and Cortex-M7 alike; unit tests sit beside the code (*_test.cpp).
foreach(dir core params control estimation rcac failure failsafe mavlink ulog plan)
  add_subdirectory(${dir})
endforeach()
