# SPDX-License-Identifier: MIT
# Reading input files: one path for every JSON and TOML input (clear errors, bounded depth and size).
find_package(tomlplusplus REQUIRED)
add_library(sim_io STATIC input_file.cpp json_input.cpp output_file.cpp toml_input.cpp)
target_include_directories(sim_io PUBLIC ${PROJECT_SOURCE_DIR})
# toml++ stays private: only TOML readers (who link tomlplusplus::tomlplusplus themselves) see its
# compile options, so the JSON readers' objects do not change with them.
target_link_libraries(sim_io PUBLIC fc_ulog nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus fc_warnings)

fc_add_test(input_file_test SOURCES input_file_test.cpp LIBS sim_io tomlplusplus::tomlplusplus)
fc_add_test(output_file_test SOURCES output_file_test.cpp LIBS sim_io)
fc_add_test(ulog_file_sink_test SOURCES ulog_file_sink_test.cpp LIBS sim_io)
