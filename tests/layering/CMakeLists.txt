# SPDX-License-Identifier: MIT
# The include rules. layering_link_graph: a target includes only the headers of the modules it is
# or links (the link graph CMake writes at configure time, toolchain/link_graph.cmake), on every
# tree with tests (host and the QEMU board declare different targets). layering_includes: the
# hal/ and shared/ folder rules on the source tree. Each has a self-test that shows it fails on a
# planted violation. Each takes a second or two.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering_link_graph
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_link_graph.py
                 --graph ${PROJECT_BINARY_DIR}/link_graph.json)
set_tests_properties(layering_link_graph PROPERTIES TIMEOUT 60 LABELS "unit;layering")
if(NOT FC_HOST)
  return()
endif()
add_test(NAME layering_link_graph_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_link_graph_test.py
                 --graph ${PROJECT_BINARY_DIR}/link_graph.json)
add_test(NAME layering_includes
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering_includes_selftest
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_test.py)
set_tests_properties(layering_link_graph_selftest layering_includes layering_includes_selftest
                     PROPERTIES TIMEOUT 60 LABELS "unit;layering")
