# SPDX-License-Identifier: MIT
# libFuzzer targets (the fuzz preset: FC_FUZZ=ON, clang with -fsanitize=fuzzer,address,undefined):
# one per input the project reads from outside. Each is registered as a short CTest run (label
# fuzz) over its seed corpus in corpus/<target>/, bounded by a number of runs, not by time, so it
# does not depend on the machine's speed; toolchain/fuzz runs them for as long as asked.

# fc_add_fuzzer(<name> SOURCES <files...> LIBS <targets...> RUNS <n> [MAX_LEN <bytes>]): RUNS inputs
# for the CTest run, chosen so that each run takes about 10 s on one busy core of this machine.
function(fc_add_fuzzer name)
  cmake_parse_arguments(F "" "MAX_LEN;RUNS" "SOURCES;LIBS" ${ARGN})
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 8192)
  endif()
  add_executable(${name} ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS} fc_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # New inputs go to a scratch corpus in the build tree (emptied before each run, so every run starts
  # from the seeds alone); the seed corpus in the repository is only read.
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${name})
  add_test(NAME ${name}_scratch COMMAND ${CMAKE_COMMAND} -DDIR=${scratch} -P ${CMAKE_CURRENT_SOURCE_DIR}/empty_dir.cmake)
  add_test(NAME ${name}
           COMMAND ${name} -runs=${F_RUNS} -seed=1 -max_len=${F_MAX_LEN} -timeout=10 -print_final_stats=1
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${scratch}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name}_scratch PROPERTIES LABELS "fuzz" FIXTURES_SETUP ${name}_scratch)
  set_tests_properties(${name} PROPERTIES LABELS "fuzz" TIMEOUT 300 FIXTURES_REQUIRED ${name}_scratch)
  # The options toolchain/fuzz runs the target with for its long runs.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.options "-max_len=${F_MAX_LEN} -timeout=10\n")
endfunction()

fc_add_fuzzer(mavlink_parser_fuzz SOURCES mavlink_parser_fuzz.cpp LIBS fc_mavlink MAX_LEN 4096 RUNS 20000)
fc_add_fuzzer(failure_table_fuzz SOURCES failure_table_fuzz.cpp LIBS sim_failure RUNS 5000)
fc_add_fuzzer(plan_fuzz SOURCES plan_fuzz.cpp LIBS sim_plan sim_io RUNS 3000)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
# The airframe loader and its physical checks, without the ODE model and sensors of sim_physics.
fc_add_fuzzer(airframe_fuzz
  SOURCES airframe_fuzz.cpp
          ${PROJECT_SOURCE_DIR}/sim/physics/airframe_loader.cpp
          ${PROJECT_SOURCE_DIR}/sim/physics/airframe_check.cpp
          ${PROJECT_SOURCE_DIR}/sim/physics/airframe.cpp
  LIBS sim_io fc_core fc_eigen nlohmann_json::nlohmann_json fmt::fmt
  RUNS 2000)
# The design file's reader and the design's validation, without the rest of sim_experiment (the
# ensemble runner, flights, reports) and of sim_sitl: only the SITL parameter table is needed.
find_package(tomlplusplus REQUIRED)
fc_add_fuzzer(design_file_fuzz
  SOURCES design_file_fuzz.cpp
          ${PROJECT_SOURCE_DIR}/sim/experiment/design_file.cpp
          ${PROJECT_SOURCE_DIR}/sim/experiment/experiment_design.cpp
          ${PROJECT_SOURCE_DIR}/sim/experiment/controller_spec.cpp
          ${PROJECT_SOURCE_DIR}/sim/experiment/failure_profile_adapter.cpp
          ${PROJECT_SOURCE_DIR}/sim/sitl/flight_app_autopilot.cpp
          ${PROJECT_SOURCE_DIR}/sim/sitl/estimator_feed.cpp
          ${PROJECT_SOURCE_DIR}/sim/failure/failure_table_file.cpp
          ${PROJECT_SOURCE_DIR}/sim/failure/failure_analysis.cpp
          ${PROJECT_SOURCE_DIR}/sim/failure/linear_solve.cpp
  LIBS sim_io sim_cli_params fw_app fc_failure tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
       fmt::fmt
  RUNS 1500)
