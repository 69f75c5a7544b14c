# SPDX-License-Identifier: MIT
# Host-only: physics, SITL, experiment tools and the command-line tool `fwsim`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

# Each subcommand lives in its own *_command.cpp and registers itself (sim/cli/command_registry.hpp);
# subdirectories add their command files and libraries to this target.
add_executable(fwsim cli/main.cpp cli/command_registry.cpp)
target_include_directories(fwsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fwsim PRIVATE fc_warnings CLI11::CLI11 fmt::fmt)

foreach(dir io cli physics sitl hil failure dtw plan experiment report budget)
  add_subdirectory(${dir})
endforeach()
