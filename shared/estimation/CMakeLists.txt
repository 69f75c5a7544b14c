# SPDX-License-Identifier: MIT
# The onboard estimator: an EKF in the style of PX4 v1.10's EKF2 (see README.md).
# Every *.cpp here is part of fc_estimation; every *_test.cpp is one unit test.
file(GLOB FC_ESTIMATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FC_ESTIMATION_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(fc_estimation STATIC ${FC_ESTIMATION_SOURCES})
target_link_libraries(fc_estimation PUBLIC fc_core PRIVATE fc_warnings)

file(GLOB FC_ESTIMATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${FC_ESTIMATION_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  fc_add_test(${test_name} SOURCES ${test_source} LIBS fc_estimation)
endforeach()
