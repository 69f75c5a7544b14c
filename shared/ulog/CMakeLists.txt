# SPDX-License-Identifier: MIT
# ULog (PX4 log format) writer into a caller-provided byte sink, and the testbed's topics.
add_library(fc_ulog STATIC ulog_writer.cpp flight_log.cpp)
target_link_libraries(fc_ulog PUBLIC fc_core fc_params PRIVATE fc_warnings)

fc_add_test(ulog_writer_test SOURCES ulog_writer_test.cpp LIBS fc_ulog)
fc_add_test(ulog_topic_test SOURCES topic_test.cpp LIBS fc_ulog)
