# SPDX-License-Identifier: MIT
# QGroundControl .plan import/export around PX4's map projection, and `fwsim plan`.
add_library(sim_plan STATIC map_projection.cpp qgc_plan.cpp)
target_include_directories(sim_plan PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_plan PUBLIC fc_core fc_control fc_plan nlohmann_json::nlohmann_json PRIVATE sim_io fmt::fmt fc_warnings)

target_sources(fwsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plan_command.cpp)
target_link_libraries(fwsim PRIVATE sim_plan sim_dtw fc_plan)

fc_add_test(map_projection_test SOURCES map_projection_test.cpp LIBS sim_plan)
fc_add_test(qgc_plan_test SOURCES qgc_plan_test.cpp LIBS sim_plan fc_plan fc_control)
