# SPDX-License-Identifier: MIT
# Host side of the timing budgets: the trace recorder and `fwsim budget` (record, report).
find_package(fmt REQUIRED)  # imported targets are directory-scoped
add_library(sim_budget STATIC trace_recorder.cpp budget_report.cpp)
target_include_directories(sim_budget PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_budget PUBLIC sim_sitl sim_io fw_app fmt::fmt PRIVATE fc_warnings)

target_sources(fwsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/budget_command.cpp)
target_link_libraries(fwsim PRIVATE sim_budget)

fc_add_test(budget_report_test SOURCES budget_report_test.cpp LIBS sim_budget)
fc_add_test(trace_recorder_test SOURCES trace_recorder_test.cpp LIBS sim_budget)
# The portable firmware pieces, tested on the host (the budget image itself is qemu-m7 only).
