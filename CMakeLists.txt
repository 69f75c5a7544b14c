# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(fwfail VERSION 0.1.0 LANGUAGES C CXX ASM)

# Which target this build tree is for: host (SITL, tools, tests) or a board, i.e. a folder
# firmware/boards/<board>/ that declares itself (CMakeLists.txt with fw_board, CMakePresets.json).
file(GLOB fc_board_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/firmware/boards
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/boards/*/CMakeLists.txt)
list(TRANSFORM fc_board_files REPLACE "/CMakeLists.txt$" "")
set(FC_BOARD "host" CACHE STRING "host | ${fc_board_files}")
set_property(CACHE FC_BOARD PROPERTY STRINGS host ${fc_board_files})
if(NOT FC_BOARD STREQUAL "host" AND NOT FC_BOARD IN_LIST fc_board_files)
  message(FATAL_ERROR "FC_BOARD=${FC_BOARD}: no such board (host or one of: ${fc_board_files})")
endif()
option(FC_BUILD_TESTS "Build the test suite" ON)
# The `fuzz` preset: clang, libFuzzer targets only (tests/fuzz); the rest of the tree is declared
# (so the targets can link its libraries) but not built.
option(FC_FUZZ "Build only the libFuzzer targets and the libraries they link" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

include(toolchain/project.cmake)
include(toolchain/link_graph.cmake)
if(FC_BUILD_TESTS)
  enable_testing()
endif()

if(FC_FUZZ)
  if(NOT FC_HOST OR FC_BUILD_TESTS OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FC_FUZZ needs FC_BOARD=host, FC_BUILD_TESTS=OFF and clang (use the fuzz preset)")
  endif()
  enable_testing()
  add_subdirectory(shared EXCLUDE_FROM_ALL)
  add_subdirectory(hal EXCLUDE_FROM_ALL)
  add_subdirectory(firmware EXCLUDE_FROM_ALL)
  add_subdirectory(sim EXCLUDE_FROM_ALL)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(shared)
add_subdirectory(hal)
add_subdirectory(firmware)
if(FC_HOST)
  add_subdirectory(sim)
endif()
if(FC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
