# SPDX-License-Identifier: MIT
target_sources(fwsim PRIVATE params_command.cpp param_overrides.cpp)
target_link_libraries(fwsim PRIVATE fw_app nlohmann_json::nlohmann_json)
