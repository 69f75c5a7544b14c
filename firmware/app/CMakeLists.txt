# SPDX-License-Identifier: MIT
# The flight application: portable (builds for every board and for SITL), no heap.
add_library(fw_app STATIC flight_app.cpp app_config.cpp sensor_input.cpp sensor_failure_input.cpp
                           imu_selection.cpp
                           sensor_monitors.cpp)
# Its parameter table (param_table.hpp) includes the Hilbert plan generator's PLN_* entries.
target_include_directories(fw_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fw_app PUBLIC fw_perf fc_control fc_estimation fc_rcac fc_failure fc_failsafe fc_params fc_plan hal_interface
                             PRIVATE fc_warnings)
fc_add_test(flight_app_test SOURCES flight_app_test.cpp LIBS fw_app)
