# SPDX-License-Identifier: MIT
add_library(fc_core INTERFACE)
target_include_directories(fc_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fc_core INTERFACE fc_eigen)
target_compile_features(fc_core INTERFACE cxx_std_20)
fc_add_test(sin_cos_test SOURCES sin_cos_test.cpp LIBS fc_core)
fc_add_test(fast_atan2_test SOURCES fast_atan2_test.cpp LIBS fc_core)
fc_add_test(little_endian_test SOURCES little_endian_test.cpp LIBS fc_core)
fc_add_test(schedule_test SOURCES schedule_test.cpp LIBS fc_core)
