# SPDX-License-Identifier: MIT
# fw_text: console text without printf (a fixed-capacity line, no heap, safe in fault handlers),
# used by the perf reports, the board console, the self-tests and the budget image (header-only).
add_library(fw_text INTERFACE)
target_include_directories(fw_text INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(fw_text INTERFACE cxx_std_20)

fc_add_test(text_buffer_test SOURCES text_buffer_test.cpp LIBS fw_text)
