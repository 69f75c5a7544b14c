# SPDX-License-Identifier: MIT
add_library(fc_core INTERFACE)
target_include_directories(fc_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_core INTERFACE fc_eigen)
target_compile_features(fc_core INTERFACE cxx_std_20)
