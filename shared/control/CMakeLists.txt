# SPDX-License-Identifier: MIT
# PX4 v1.10 fixed-wing control laws (ECL attitude_fw, L1, TECS), mission logic and the mixer.
# Every *.cpp here is part of fc_control; every *_test.cpp is one unit test.
file(GLOB FC_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FC_CONTROL_SOURCES EXCLUDE REGEX "_test\\.cpp$")
if(FC_CONTROL_SOURCES)
  add_library(fc_control STATIC ${FC_CONTROL_SOURCES})
  target_link_libraries(fc_control PUBLIC fc_core fc_params PRIVATE fc_warnings)
else()
  add_library(fc_control INTERFACE)
  target_link_libraries(fc_control INTERFACE fc_core fc_params)
endif()

file(GLOB FC_CONTROL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${FC_CONTROL_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  fc_add_test(${test_name} SOURCES ${test_source} LIBS fc_control)
endforeach()
