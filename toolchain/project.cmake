# SPDX-License-Identifier: MIT
# Project-wide build rules shared by every target: warnings, embedded flags, Eigen, test helper.

if(FC_BOARD STREQUAL "host")
  set(FC_HOST ON)
  # Lets tests switch Eigen's allocations off around update() and prove none happen.
  add_compile_definitions(EIGEN_RUNTIME_NO_MALLOC)
else()
  set(FC_HOST OFF)
  if(NOT CMAKE_CROSSCOMPILING)
    message(FATAL_ERROR "FC_BOARD=${FC_BOARD} needs -DCMAKE_TOOLCHAIN_FILE=toolchain/arm-none-eabi.cmake")
  endif()
  if(NOT FC_CORE)
    set(FC_CORE cortex-m7)
  endif()
  include(${CMAKE_CURRENT_LIST_DIR}/${FC_CORE}.cmake)
  add_compile_options(${FC_CPU_FLAGS} -ffunction-sections -fdata-sections
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions> $<$<COMPILE_LANGUAGE:CXX>:-fno-rtti>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-use-cxa-atexit>)
  add_link_options(${FC_CPU_FLAGS} -Wl,--gc-sections)
  add_compile_definitions(${FC_CPU_DEFINITIONS})
  # Flight code on target is float; Eigen must never allocate.
  add_compile_definitions(EIGEN_NO_MALLOC EIGEN_NO_IO EIGEN_NO_DEBUG)
endif()

# No code of ours reads errno after a math call. Without errno a square root is one instruction
# (vsqrt.f32 / sqrtsd) instead of the instruction, a check and a library call for a negative
# argument; values are unchanged. PX4 v1.10 builds its flight code with it (its common flags).
add_compile_options(-fno-math-errno)

# -Wall -Wextra -Werror on every target and every file of ours.
add_library(fc_warnings INTERFACE)
target_compile_options(fc_warnings INTERFACE -Wall -Wextra -Werror -Wshadow -Wdouble-promotion
                                             $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>)

# Eigen is header-only; on Arm it is used from the same Debian headers (fixed-size, no malloc).
find_path(EIGEN3_INCLUDE_DIR Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
add_library(fc_eigen INTERFACE)
target_include_directories(fc_eigen SYSTEM INTERFACE ${EIGEN3_INCLUDE_DIR})

if(FC_HOST AND FC_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# fc_add_test(<name> SOURCES <files...> LIBS <targets...> [DEFINITIONS <defs...>] [TIMEOUT <s>]
#             [LABELS <labels...>]): one GoogleTest executable, one CTest entry (host builds only).
function(fc_add_test name)
  if(NOT (FC_HOST AND FC_BUILD_TESTS))
    return()
  endif()
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_definitions(${name} PRIVATE ${T_DEFINITIONS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} fc_warnings GTest::gtest GTest::gtest_main)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "unit;${T_LABELS}")
endfunction()
