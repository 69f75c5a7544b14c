# SPDX-License-Identifier: MIT
# Closed-loop scenario, firmware-in-QEMU, interoperability and budget tests.
# (Host unit tests sit beside the code they test.)
foreach(dir scenario firmware hil interop experiment budget cli load layering)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
