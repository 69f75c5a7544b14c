# SPDX-License-Identifier: MIT
# Interoperability: independent npm readers (node-mavlink, @foxglove/ulog, pinned by package-lock.json)
# check the frames and logs our codec and writer produce. Host builds only.
if(NOT FC_HOST)
  return()
endif()

add_executable(interop_writer interop_writer.cpp)
target_link_libraries(interop_writer PRIVATE fc_mavlink fc_ulog fc_params sim_io fc_warnings)

find_program(FC_NODE node)
if(NOT FC_NODE)
  message(WARNING "interop: node not found, interop tests not added (run toolchain/bootstrap)")
  return()
endif()

foreach(check mavlink ulog)
  add_test(NAME interop_${check}
           COMMAND ${FC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_${check}.cjs $<TARGET_FILE:interop_writer>
                   ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(interop_${check} PROPERTIES LABELS "interop" TIMEOUT 60)
endforeach()

# Flight Review's first steps on real flight logs: the quick experiment's (it flies nothing itself).
if(FC_BUILD_TESTS)
  add_test(NAME interop_flight_review
           COMMAND ${FC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_flight_review.cjs
                   ${CMAKE_BINARY_DIR}/tests/experiment/quick_run/quick/flights)
  set_tests_properties(interop_flight_review PROPERTIES LABELS "experiment;interop" TIMEOUT 120
                                                        FIXTURES_REQUIRED experiment_quick_out)
endif()
