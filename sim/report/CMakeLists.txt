# SPDX-License-Identifier: MIT
# sim_report: the experiment's HTML page and its SVG figures (paths, failure timeline, box plots).
add_library(sim_report STATIC svg_plot.cpp path_figure.cpp timeline_figure.cpp box_plot_figure.cpp paired_figure.cpp
                              html_report.cpp)
target_include_directories(sim_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_report PUBLIC sim_dtw PRIVATE fc_failure sim_io fmt::fmt fc_warnings)

fc_add_test(svg_plot_test SOURCES svg_plot_test.cpp LIBS sim_report)
fc_add_test(timeline_figure_test SOURCES timeline_figure_test.cpp LIBS sim_report fc_failure)
