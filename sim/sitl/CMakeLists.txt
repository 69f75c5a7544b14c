# SPDX-License-Identifier: MIT
# sim_sitl: the in-process lock-step runner, scenario, CSV log, flight summary, reference autopilot.
add_library(sim_sitl STATIC basic_autopilot.cpp csv_log_writer.cpp estimator_feed.cpp flight_app_autopilot.cpp missions.cpp scenario.cpp
                            ode_floor.cpp sitl_runner.cpp)
target_link_libraries(sim_sitl PUBLIC sim_physics sim_io hal_host fw_app fc_estimation fmt::fmt PRIVATE fw_hil fc_warnings)

target_sources(fwsim PRIVATE fly_command.cpp bench_command.cpp)
target_link_libraries(fwsim PRIVATE sim_sitl)

fc_add_test(sitl_runner_test SOURCES sitl_runner_test.cpp LIBS sim_sitl)
if(FC_BUILD_TESTS)
  add_test(NAME bench_sim COMMAND fwsim bench-sim --repeat 1)
  set_tests_properties(bench_sim PROPERTIES LABELS "benchmark" TIMEOUT 300)
endif()
