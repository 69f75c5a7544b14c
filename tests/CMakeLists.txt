# SPDX-License-Identifier: MIT
# Closed-loop scenario, firmware-in-QEMU, interoperability, budget, CLI, load and layering tests.
# (Host unit tests sit beside the code they test.)
foreach(dir scenario firmware hil interop experiment budget cli load layering)
  add_subdirectory(${dir})
endforeach()
