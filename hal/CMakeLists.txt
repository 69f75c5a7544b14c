# SPDX-License-Identifier: MIT
# Interfaces are C++20 concepts (header-only); each board picks its backend library by target.
add_library(hal_interface INTERFACE)
target_include_directories(hal_interface INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(hal_interface INTERFACE cxx_std_20)

if(FC_HOST AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/host/CMakeLists.txt)
  add_subdirectory(host)
elseif(FC_BOARD STREQUAL "pixhawk4" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stm32f7/CMakeLists.txt)
  add_subdirectory(stm32f7)
elseif(FC_BOARD STREQUAL "qemu-m7" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mps2/CMakeLists.txt)
  add_subdirectory(mps2)
endif()
