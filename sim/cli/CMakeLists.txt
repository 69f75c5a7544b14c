# SPDX-License-Identifier: MIT
# sim_cli_params: "NAME=VALUE" parameter settings checked against the flight application's table,
# shared by every subcommand that takes --param (and by the experiment's design file).
# parse_switch_windows: the --failure-switch windows of fly and hil.
add_library(sim_cli_params STATIC param_overrides.cpp switch_windows.cpp)
target_include_directories(sim_cli_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_cli_params PUBLIC fw_app hal_host CLI11::CLI11 fmt::fmt PRIVATE fc_warnings)

target_sources(fwsim PRIVATE params_command.cpp)
target_link_libraries(fwsim PRIVATE sim_cli_params fw_app nlohmann_json::nlohmann_json)

fc_add_test(param_overrides_test SOURCES param_overrides_test.cpp LIBS sim_cli_params)
fc_add_test(switch_windows_test SOURCES switch_windows_test.cpp LIBS sim_cli_params)
