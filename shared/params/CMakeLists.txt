# SPDX-License-Identifier: MIT
add_library(fc_params STATIC param_store.cpp)
target_link_libraries(fc_params PUBLIC fc_core PRIVATE fc_warnings)
fc_add_test(param_store_test SOURCES param_store_test.cpp LIBS fc_params)
