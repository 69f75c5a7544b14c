# SPDX-License-Identifier: MIT
# fwsim against unwritable outputs and unreadable inputs: a clear error naming the file and a
# non-zero exit status, never exit 0 with a short file, never an abort.
if(NOT FC_HOST OR NOT FC_BUILD_TESTS)
  return()
endif()
set(expect bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR})
file(MAKE_DIRECTORY ${work}/a_directory)
file(WRITE ${work}/huge_mass.json "{\"name\": \"x\", \"mass_kg\": 1e309}")

# Outputs: /dev/full takes nothing (ENOSPC).
add_test(NAME fwsim_fly_log_dev_full
         COMMAND ${expect} 1 "^fwsim: --log: /dev/full: cannot write: No space left on device$"
                 $<TARGET_FILE:fwsim> fly --duration 10 --log /dev/full)
add_test(NAME fwsim_fly_stdout_dev_full
         COMMAND bash -c "$<TARGET_FILE:fwsim> fly --duration 1 > /dev/full 2> ${work}/stdout_full.err; rc=$?; cat ${work}/stdout_full.err; [ $rc -eq 1 ] && grep -q 'standard output: write error' ${work}/stdout_full.err")
add_test(NAME fwsim_plan_write_dev_full
         COMMAND ${expect} 2 "/dev/full: cannot write: No space left on device"
                 $<TARGET_FILE:fwsim> plan write -o /dev/full)
add_test(NAME fwsim_budget_record_dev_full
         COMMAND ${expect} 2 "/dev/full: cannot write: No space left on device"
                 $<TARGET_FILE:fwsim> budget record --duration 2 --failure-on 1 -o /dev/full)
# A recording whose own flight raised a sensor check (the joint chain's sensor failures from 5 s)
# is refused before anything is written: the budget replay judges a flight without sensor faults.
add_test(NAME fwsim_budget_record_sensor_fault
         COMMAND bash -c "rm -f ${work}/sensor_fault.bin; \
           ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh 1 \
           'a sensor check fired in the recorded flight at [0-9.]+ s' \
           $<TARGET_FILE:fwsim> budget record --duration 40 --failure-on 5 \
           --param FW_AF_SNS_EN=1 -o ${work}/sensor_fault.bin \
           && [ ! -e ${work}/sensor_fault.bin ]")

# Inputs: a number beyond the double range, a directory given as a file.
add_test(NAME fwsim_fly_airframe_out_of_range
         COMMAND ${expect} 2 "huge_mass.json: mass_kg: number 1e309 is beyond the range of a double"
                 $<TARGET_FILE:fwsim> fly --airframe ${work}/huge_mass.json)
add_test(NAME fwsim_fly_airframe_directory
         COMMAND ${expect} 2 "a_directory: is a directory, not a file"
                 $<TARGET_FILE:fwsim> fly --airframe ${work}/a_directory)
add_test(NAME fwsim_failure_table_directory
         COMMAND ${expect} 2 "a_directory: is a directory, not a file"
                 $<TARGET_FILE:fwsim> failure --table ${work}/a_directory)
# --state: a bad value, the estimate without a ground alignment or without an estimator.
add_test(NAME fwsim_fly_state_unknown
         COMMAND ${expect} 2 "^fwsim: --state 'ekf': expected truth or estimate$"
                 $<TARGET_FILE:fwsim> fly --state ekf)
add_test(NAME fwsim_fly_state_estimate_in_air
         COMMAND ${expect} 2 "^fwsim: --state estimate: the estimator aligns on the ground; it needs --launch catapult$"
                 $<TARGET_FILE:fwsim> fly --state estimate --launch air)
add_test(NAME fwsim_fly_state_estimate_basic
         COMMAND ${expect} 2 "^fwsim: --state estimate: the basic autopilot has no estimator; it needs --state truth$"
                 $<TARGET_FILE:fwsim> fly --state estimate --autopilot basic)
# The default rule, said in the summary: the estimate; truth for an in-air start and the basic
# autopilot (2 s flights each).
add_test(NAME fwsim_fly_state_default
         COMMAND bash -c "set -e; f=$<TARGET_FILE:fwsim>; \
           $f fly --duration 2 | grep -q ' state estimate$'; \
           $f fly --duration 2 --launch air | grep -q ' state truth (the default for --launch air: the estimator aligns on the ground)$'; \
           $f fly --duration 2 --autopilot basic | grep -q ' state truth (the default for --autopilot basic: it has no estimator)$'; \
           $f fly --duration 2 --state truth | grep -q ' state truth$'")
set_tests_properties(fwsim_fly_log_dev_full fwsim_fly_stdout_dev_full fwsim_plan_write_dev_full
                     fwsim_budget_record_dev_full fwsim_budget_record_sensor_fault
                     fwsim_fly_airframe_out_of_range fwsim_fly_airframe_directory
                     fwsim_failure_table_directory fwsim_fly_state_unknown
                     fwsim_fly_state_estimate_in_air fwsim_fly_state_estimate_basic
                     fwsim_fly_state_default PROPERTIES LABELS "unit;cli" TIMEOUT 120)

# A user failure table flies in fwsim fly and in an experiment condition: only its states are
# visited, the hash is recorded and checked on resume (40 s + 3 x 60 s simulated, under a second).
add_test(NAME fwsim_fly_failure_table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fly_failure_table_test.sh $<TARGET_FILE:fwsim>
                 ${PROJECT_SOURCE_DIR}/shared/failure/testdata/example_table.json ${work}/fly_failure_table)
set_tests_properties(fwsim_fly_failure_table PROPERTIES LABELS "unit;cli" TIMEOUT 120)
