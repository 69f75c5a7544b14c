# SPDX-License-Identifier: MIT
# DTW of flown tracks against plans (exact and Sakoe-Chiba, O(n) memory, optional path), plan
# resampling, statistics and the self-similarity baseline; the `fwsim bench-dtw` benchmark.
add_library(sim_dtw STATIC dtw.cpp dtw_sweep.cpp resample.cpp statistics.cpp track_comparison.cpp)
target_include_directories(sim_dtw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_dtw PUBLIC fc_core PRIVATE fc_warnings)
# The sweep vectorises its sqrt only without errno; no FMA contraction keeps every kernel bit-identical.
set_source_files_properties(dtw_sweep.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-ffp-contract=off")

target_sources(fwsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bench_dtw_command.cpp)
target_link_libraries(fwsim PRIVATE sim_dtw)

fc_add_test(dtw_test SOURCES dtw_test.cpp LIBS sim_dtw)
fc_add_test(resample_test SOURCES resample_test.cpp LIBS sim_dtw)
fc_add_test(statistics_test SOURCES statistics_test.cpp LIBS sim_dtw)
fc_add_test(track_comparison_test SOURCES track_comparison_test.cpp LIBS sim_dtw)

if(FC_BUILD_TESTS)
  # The suite runs the benchmark and its gate but gates on no speed: a slow or shared CI machine
  # must not fail it. The 1e9 cells/s check is a command of its own (README.md in this folder).
  add_test(NAME bench_dtw COMMAND fwsim bench-dtw --sizes 1000,10000)
  set_tests_properties(bench_dtw PROPERTIES LABELS "benchmark" TIMEOUT 120)
  # A rate no machine reaches: the gate must refuse it, by name, with exit status 1 (a failed
  # check; bad input is 2). tests/cli/expect_error.sh checks both.
  add_test(NAME bench_dtw_gate
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/expect_error.sh 1
                   "ran below --require-rate 1e\\+15"
                   $<TARGET_FILE:fwsim> bench-dtw --sizes 10000 --require-rate 1e15)
  set_tests_properties(bench_dtw_gate PROPERTIES LABELS "benchmark" TIMEOUT 120)
endif()
