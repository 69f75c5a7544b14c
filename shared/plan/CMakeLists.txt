# SPDX-License-Identifier: MIT
# Hilbert flight plans (the paper's recursion) assembled into a mission, and the geofence and rally
# points of a plan with PX4's breach check; portable, no heap.
add_library(fc_plan STATIC hilbert_curve.cpp hilbert_mission.cpp geofence.cpp geofence_params.cpp
                           geofence_monitor.cpp)
target_link_libraries(fc_plan PUBLIC fc_core fc_params PRIVATE fc_warnings)

fc_add_test(hilbert_curve_test SOURCES hilbert_curve_test.cpp LIBS fc_plan)
fc_add_test(hilbert_mission_test SOURCES hilbert_mission_test.cpp LIBS fc_plan)
fc_add_test(geofence_test SOURCES geofence_test.cpp LIBS fc_plan)
