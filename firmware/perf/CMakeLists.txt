# SPDX-License-Identifier: MIT
# fw_perf: what the boards, the HIL link and the budget image measure with, in one place
# (header-only, portable): the per-task counter, the one budget table (tasks, names, short names,
# budgets), the console and MAVLink reports, the cost reader, the parser timer, and the budget
# trace format that the host records (sim/budget) and the budget image replays.
add_library(fw_perf INTERFACE)
target_include_directories(fw_perf INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(fw_perf INTERFACE fw_text fc_mavlink fc_core fc_estimation hal_interface)

fc_add_test(perf_report_test SOURCES perf_report_test.cpp LIBS fw_perf fw_app)
fc_add_test(budget_trace_test SOURCES budget_trace_test.cpp LIBS fw_perf fw_app)
fc_add_test(board_perf_test SOURCES board_perf_test.cpp LIBS fw_perf fw_hil fw_board_support)
