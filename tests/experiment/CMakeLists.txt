# SPDX-License-Identifier: MIT
# A tiny experiment end to end (the unit tests sit in sim/experiment), its ULogs read by
# @foxglove/ulog, its report in headless Chromium, and sharding on a real Slurm.
if(NOT FC_HOST)
  return()
endif()

if(NOT FC_BUILD_TESTS)
  return()
endif()
set(work ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME experiment_quick
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quick_experiment_test.sh $<TARGET_FILE:fwsim> ${work}/quick_run)
set_tests_properties(experiment_quick PROPERTIES LABELS "experiment" TIMEOUT 600 FIXTURES_SETUP experiment_quick_out)

find_program(FC_NODE node)
if(FC_NODE)
  add_test(NAME experiment_ulog_interop
           COMMAND ${FC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_experiment_ulog.cjs ${work}/quick_run/quick)
  set_tests_properties(experiment_ulog_interop PROPERTIES LABELS "experiment;interop" TIMEOUT 120
                                                          FIXTURES_REQUIRED experiment_quick_out)
endif()
add_test(NAME experiment_report_chromium
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_report_chromium.sh ${work}/quick_run/quick ${work}/chromium)
set_tests_properties(experiment_report_chromium PROPERTIES LABELS "experiment;interop" TIMEOUT 300 SKIP_RETURN_CODE 77
                                                           FIXTURES_REQUIRED experiment_quick_out)

add_test(NAME experiment_slurm
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_experiment_test.sh $<TARGET_FILE:fwsim>
                 ${PROJECT_SOURCE_DIR}/sim/experiment/slurm/experiment.sbatch ${work}/slurm)
set_tests_properties(experiment_slurm PROPERTIES LABELS "slurm;experiment" TIMEOUT 900 SKIP_RETURN_CODE 77)
