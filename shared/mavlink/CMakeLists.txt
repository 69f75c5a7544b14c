# SPDX-License-Identifier: MIT
# MAVLink v2 codec for the HIL link: typed messages, frame encoder, byte-at-a-time parser.
add_library(fc_mavlink STATIC frame_encoder.cpp parser.cpp)
target_link_libraries(fc_mavlink PUBLIC fc_core PRIVATE fc_warnings)

fc_add_test(mavlink_codec_test SOURCES codec_test.cpp LIBS fc_mavlink)
fc_add_test(mavlink_parser_test SOURCES parser_test.cpp LIBS fc_mavlink)
