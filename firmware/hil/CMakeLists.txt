# SPDX-License-Identifier: MIT
# fw_hil: the firmware's end of the MAVLink HIL link. Portable (every board and the host), no heap.
add_library(fw_hil STATIC hil_link.cpp hil_sensor_input.cpp gcs_server.cpp)
target_include_directories(fw_hil PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fw_hil PUBLIC fw_app fw_perf fc_mavlink fc_control fc_failure fc_failsafe fc_params hal_interface fc_core PRIVATE fc_warnings)

fc_add_test(hil_link_test SOURCES hil_link_test.cpp LIBS fw_hil)
fc_add_test(hil_sensor_input_test SOURCES hil_sensor_input_test.cpp LIBS fw_hil)
fc_add_test(gcs_server_test SOURCES gcs_server_test.cpp LIBS fw_hil fw_app)
