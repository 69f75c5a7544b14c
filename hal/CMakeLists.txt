# SPDX-License-Identifier: MIT
# Interfaces are C++20 concepts (header-only); each board picks its backend library by target.
# Backends: host (SITL), and on the Cortex-M7 core (cortex_m7/) the chips stm32f7 and mps2. A
# backend includes its own folder, the core folder and hal/*.hpp only (tests/layering checks it).
add_library(hal_interface INTERFACE)
target_include_directories(hal_interface INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(hal_interface INTERFACE cxx_std_20)

if(FC_HOST)
  add_subdirectory(host)
else()
  add_subdirectory(cortex_m7)
endif()
# Each chip folder declares its library on every Arm build (a board links the one it names in
# fw_board); its portable pieces' unit tests build on the host.
add_subdirectory(stm32f7)
add_subdirectory(mps2)
