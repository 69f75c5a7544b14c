# SPDX-License-Identifier: MIT
# ULog (PX4 log format) writer into a caller-provided byte sink, and the topics we log: PX4 v1.10 names,
# fields and types, and the testbed's own.
add_library(fc_ulog STATIC ulog_writer.cpp flight_log.cpp)
target_link_libraries(fc_ulog PUBLIC fc_core fc_params fc_failsafe PRIVATE fc_warnings)

fc_add_test(ulog_writer_test SOURCES ulog_writer_test.cpp LIBS fc_ulog)
fc_add_test(ulog_topic_test SOURCES topic_test.cpp LIBS fc_ulog)
fc_add_test(ulog_log_schedule_test SOURCES log_schedule_test.cpp LIBS fc_ulog)
