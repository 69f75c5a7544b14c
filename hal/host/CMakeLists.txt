# SPDX-License-Identifier: MIT
# hal_host: the SITL backend of the HAL concepts (clock, PWM/actuator sink, scripted RC, console).
add_library(hal_host INTERFACE)
target_link_libraries(hal_host INTERFACE hal_interface fc_core)
fc_add_test(hal_host_test SOURCES hal_host_test.cpp LIBS hal_host)
