# SPDX-License-Identifier: MIT
# Hilbert flight plans (the paper's recursion) assembled into a mission; portable, no heap.
add_library(fc_plan STATIC hilbert_curve.cpp hilbert_mission.cpp)
target_link_libraries(fc_plan PUBLIC fc_core fc_params PRIVATE fc_warnings)

fc_add_test(hilbert_curve_test SOURCES hilbert_curve_test.cpp LIBS fc_plan)
fc_add_test(hilbert_mission_test SOURCES hilbert_mission_test.cpp LIBS fc_plan)
