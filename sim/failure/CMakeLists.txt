# SPDX-License-Identifier: MIT
# Host-side analysis of the compound failure chain and the `fwsim failure` subcommand.
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

add_library(sim_failure STATIC failure_analysis.cpp failure_table_file.cpp failure_timeline_csv.cpp
                               linear_solve.cpp failure_model.cpp failure_observations.cpp
                               failure_log_reader.cpp failure_fit.cpp special_functions.cpp)
target_include_directories(sim_failure PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_failure PUBLIC fc_failure nlohmann_json::nlohmann_json fmt::fmt
                                  PRIVATE sim_io sim_cli_params fc_ulog fc_warnings)

target_sources(fwsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/failure_command.cpp
                             ${CMAKE_CURRENT_SOURCE_DIR}/failure_fit_command.cpp)
target_link_libraries(fwsim PRIVATE sim_failure)

fc_add_test(failure_analysis_test SOURCES failure_analysis_test.cpp LIBS sim_failure TIMEOUT 60)
fc_add_test(failure_fit_test SOURCES failure_fit_test.cpp LIBS sim_failure fc_ulog TIMEOUT 120)
fc_add_test(failure_model_test SOURCES failure_model_test.cpp LIBS sim_failure fw_app sim_cli_params)
set(testdata FC_FAILURE_TESTDATA="${PROJECT_SOURCE_DIR}/shared/failure/testdata")
fc_add_test(failure_table_file_test SOURCES failure_table_file_test.cpp LIBS sim_failure
            DEFINITIONS ${testdata})
fc_add_test(failure_timeline_csv_test SOURCES failure_timeline_csv_test.cpp LIBS sim_failure
            DEFINITIONS ${testdata})

# The subcommand itself: runs, and rejects a bad table with a message naming the problem.
# Bad input must exit 2 with the message on stderr: tests/cli/expect_error.sh checks both (CTest's
# PASS_REGULAR_EXPRESSION alone ignores the exit status).
set(fc_expect_error bash ${PROJECT_SOURCE_DIR}/tests/cli/expect_error.sh)
if(FC_BUILD_TESTS)
  add_test(NAME fwsim_failure_json COMMAND fwsim failure --json)
  set_tests_properties(fwsim_failure_json PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "\"failed_fraction\"")
  add_test(NAME fwsim_failure_bad_table
           COMMAND ${fc_expect_error} 2 "state 2 \\(ELE\\+THR\\): forbidden combination"
                   $<TARGET_FILE:fwsim> failure --table ${PROJECT_SOURCE_DIR}/shared/failure/testdata/bad_forbidden_table.json)
  set_tests_properties(fwsim_failure_bad_table PROPERTIES LABELS "unit")
  # Profiles: the default is "physical"; paper2023 prints its channel mapping; bad names and
  # values are errors naming them.
  add_test(NAME fwsim_failure_default_profile COMMAND fwsim failure)
  set_tests_properties(fwsim_failure_default_profile PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "Failure profile: physical\n.*AIL_L +random")
  add_test(NAME fwsim_failure_paper2023 COMMAND fwsim failure --failure-profile paper2023)
  set_tests_properties(fwsim_failure_paper2023 PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "Failure profile: paper2023\nInjection point: channel.*RUD +-> flaps \\(none\\).*15 states")
  add_test(NAME fwsim_failure_custom COMMAND fwsim failure --failure-profile lock --param FW_AF_MODE_ELE=3)
  set_tests_properties(fwsim_failure_custom PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "Failure profile: custom.*ELE +hardover")
  add_test(NAME fwsim_failure_bad_profile
           COMMAND ${fc_expect_error} 2 "--failure-profile nope: unknown profile"
                   $<TARGET_FILE:fwsim> failure --failure-profile nope)
  add_test(NAME fwsim_failure_bad_param
           COMMAND ${fc_expect_error} 2 "--param 'FW_AF_MODE_ELE=6': 6 out of range \\[0, 5\\]"
                   $<TARGET_FILE:fwsim> failure --param FW_AF_MODE_ELE=6)
  add_test(NAME fwsim_failure_bad_param_set
           COMMAND ${fc_expect_error} 2 "FW_AF_(LB|GS)_PROB.*nothing was changed"
                   $<TARGET_FILE:fwsim> failure --param FW_AF_LB_PROB=0.7 --param FW_AF_GS_PROB=0.5)
  set_tests_properties(fwsim_failure_bad_profile fwsim_failure_bad_param fwsim_failure_bad_param_set
                       PROPERTIES LABELS "unit")
  # The joint chain over actuators and sensors (a sensor profile), with a short sampler check.
  add_test(NAME fwsim_failure_joint
           COMMAND fwsim failure --sensor-profile joint --simulate 200000)
  set_tests_properties(fwsim_failure_joint PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "Joint chain over actuators and sensors: 184 states.*GPS +loss.*GPS +0\\.[0-9]+ +[0-9.]+.*Sampler check: 200000 steps")
  add_test(NAME fwsim_failure_bad_sensor_profile
           COMMAND ${fc_expect_error} 2 "--sensor-profile nope: unknown profile \\(known: joint, drift\\)"
                   $<TARGET_FILE:fwsim> failure --sensor-profile nope)
  set_tests_properties(fwsim_failure_bad_sensor_profile PROPERTIES LABELS "unit")
endif()

# `fwsim failure fit`: the subcommand, its bad input, its benchmark run small (no speed gate: the
# 2 s for 10^7 steps is `fwsim failure fit --bench 10000000 --bench-max-s 2`, sim/failure/README.md).
if(FC_BUILD_TESTS)
  set(fit_data ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
  add_test(NAME fwsim_failure_fit_labelled
           COMMAND fwsim failure fit --param FW_AF_TRANS_FREQ=1 ${fit_data}/labelled_fleet.csv)
  set_tests_properties(fwsim_failure_fit_labelled PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "p_loop +0\\.[0-9]+ +\\[.*Likelihood-ratio test")
  add_test(NAME fwsim_failure_fit_unknown_component
           COMMAND ${fc_expect_error} 2 "bad_component.csv:4: unknown component \"AIL_X\""
                   $<TARGET_FILE:fwsim> failure fit ${fit_data}/bad_component.csv)
  set_tests_properties(fwsim_failure_fit_unknown_component PROPERTIES LABELS "unit")
  add_test(NAME fwsim_failure_fit_widen
           COMMAND ${fc_expect_error} 2
                   "labelled_fleet.csv:[0-9]+: state [A-Z_+]+ is outside the valid set.*FW_AF_MAX_ORDER=2"
                   $<TARGET_FILE:fwsim> failure fit --param FW_AF_MAX_ORDER=1 ${fit_data}/labelled_fleet.csv)
  set_tests_properties(fwsim_failure_fit_widen PROPERTIES LABELS "unit")
  add_test(NAME fwsim_failure_fit_too_few
           COMMAND ${fc_expect_error} 2
                   "too few transitions to fit: 2 steps \\(2 from ground, 0 from a failed state\\)"
                   $<TARGET_FILE:fwsim> failure fit --param FW_AF_TRANS_FREQ=1 ${fit_data}/too_few.csv)
  set_tests_properties(fwsim_failure_fit_too_few PROPERTIES LABELS "unit")
  add_test(NAME fwsim_failure_fit_bench_small COMMAND fwsim failure fit --bench 100000 --bootstrap 0)
  set_tests_properties(fwsim_failure_fit_bench_small PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "bench: 100000 observed steps")
  add_test(NAME failure_fit_experiment
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fit_experiment_test.sh $<TARGET_FILE:fwsim>
                   ${CMAKE_CURRENT_BINARY_DIR}/fit_experiment)
  set_tests_properties(failure_fit_experiment PROPERTIES LABELS "scenario" TIMEOUT 300)
endif()
