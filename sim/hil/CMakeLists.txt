# SPDX-License-Identifier: MIT
# sim_hil: the simulator's MAVLink HIL endpoint (an Autopilot for the lock-step SitlRunner), its
# TCP/serial link, the HIL-vs-SITL flight comparison, and `fwsim hil`.
add_library(sim_hil STATIC socket_port.cpp hil_endpoint.cpp hil_flight.cpp)
target_link_libraries(sim_hil PUBLIC sim_sitl fw_hil fc_mavlink fmt::fmt PRIVATE fc_warnings)

target_sources(fwsim PRIVATE hil_command.cpp)
target_link_libraries(fwsim PRIVATE sim_hil)

fc_add_test(hil_endpoint_test SOURCES hil_endpoint_test.cpp LIBS sim_hil LABELS "hil")
fc_add_test(hil_flight_test SOURCES hil_flight_test.cpp LIBS sim_hil LABELS "hil")
