# SPDX-License-Identifier: MIT
# The include rules (hal backends, the core, shared/), checked on the source tree; and the check's
# own test, which shows it fails on a forbidden include. Each takes well under a second.
if(NOT FC_HOST)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering_includes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering_includes_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_test.py)
set_tests_properties(layering_includes layering_includes_selftest PROPERTIES TIMEOUT 30 LABELS "unit;layering")
