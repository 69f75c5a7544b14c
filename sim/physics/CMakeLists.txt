# SPDX-License-Identifier: MIT
# sim_physics: the ODE 6-DOF fixed-wing model, atmosphere, wind, sensors and airframe data.
add_library(sim_physics STATIC aero_surface.cpp aircraft_model.cpp airframe.cpp airframe_check.cpp
                               airframe_loader.cpp sensor_suite.cpp)
target_include_directories(sim_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_physics PUBLIC fc_core PkgConfig::ODE nlohmann_json::nlohmann_json
                                  PRIVATE sim_io fmt::fmt fc_warnings)
target_compile_definitions(sim_physics PUBLIC FWSIM_AIRFRAME_DIR="${PROJECT_SOURCE_DIR}/sim/airframes")

fc_add_test(aero_surface_test SOURCES aero_surface_test.cpp LIBS sim_physics)
fc_add_test(fast_atan2d_test SOURCES fast_atan2d_test.cpp LIBS sim_physics)
fc_add_test(airframe_loader_test SOURCES airframe_loader_test.cpp LIBS sim_physics)
fc_add_test(dryden_turbulence_test SOURCES dryden_turbulence_test.cpp LIBS sim_physics)
fc_add_test(aircraft_model_test SOURCES aircraft_model_test.cpp LIBS sim_physics)
fc_add_test(sensor_suite_test SOURCES sensor_suite_test.cpp LIBS sim_physics)
