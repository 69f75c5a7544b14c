# SPDX-License-Identifier: MIT
# The HIL and experiment tests again, with every core but one kept busy: nothing in them may
# depend on wall-clock speed. Serial (it runs those tests itself, in this build tree) and left
# out of the sanitizer preset with the other slow checks.
if(NOT FC_HOST OR NOT FC_BUILD_TESTS)
  return()
endif()
add_test(NAME hil_experiment_under_load
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_under_load.sh ${CMAKE_CTEST_COMMAND} ${PROJECT_BINARY_DIR}
                 "^(hil|experiment)$" "^(load|slurm)$")
set_tests_properties(hil_experiment_under_load PROPERTIES LABELS "load;slow" RUN_SERIAL TRUE TIMEOUT 3600)
