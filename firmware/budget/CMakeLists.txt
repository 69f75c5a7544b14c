# SPDX-License-Identifier: MIT
# Budget image (qemu-m7 only): replays a recorded SITL flight through fw::FlightApp in QEMU and
# prints per-task and per-law instruction counts (README.md). The flight code is compiled again
# here at -O2 (the presets build Arm at -O3): PX4's reference costs are for -O2, so like is compared
# with like. -fstack-usage and -fcallgraph-info=su give the per-task stack (stack_report.py).
# It runs on a board QEMU emulates (its fw_board declares QEMU_MACHINE).
get_property(qemu_machine GLOBAL PROPERTY FW_BOARD_QEMU_MACHINE)
if(NOT qemu_machine)
  return()
endif()
get_property(board_backend GLOBAL PROPERTY FW_BOARD_BACKEND)
get_property(board_linker_script GLOBAL PROPERTY FW_BOARD_LINKER_SCRIPT)
get_property(board_sources GLOBAL PROPERTY FW_BOARD_SOURCES)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The sources of the flight application and the libraries it runs, as absolute paths.
set(FW_BUDGET_FLIGHT_SOURCES)
foreach(lib fw_app fc_control fc_rcac fc_failure fc_failsafe fc_estimation fc_params fc_plan fc_mavlink)
  get_target_property(lib_sources ${lib} SOURCES)
  get_target_property(lib_dir ${lib} SOURCE_DIR)
  foreach(src ${lib_sources})
    if(NOT IS_ABSOLUTE ${src})
      set(src ${lib_dir}/${src})
    endif()
    list(APPEND FW_BUDGET_FLIGHT_SOURCES ${src})
  endforeach()
endforeach()

# -O2 by default (PX4's reference level); -DFW_BUDGET_OPT=-O3 measures what the flight image runs.
set(FW_BUDGET_OPT "-O2" CACHE STRING "Optimisation of the flight code in the budget image")
set(common ${PROJECT_SOURCE_DIR}/firmware/boards/common)
add_executable(budget_image
  budget_main.cpp failure_bench.cpp law_bench.cpp position_bench.cpp semihost_file.cpp
  ${board_sources}
  ${FW_BUDGET_FLIGHT_SOURCES}
  $<TARGET_OBJECTS:fw_board_common>)
set_target_properties(budget_image PROPERTIES OUTPUT_NAME budget SUFFIX ".elf"
  LINK_DEPENDS "${board_linker_script};${common}/sections.ld")
target_include_directories(budget_image PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(budget_image PRIVATE ${board_backend} fw_board_common fw_perf fw_hil
                      hal_interface fc_core fc_params fc_warnings)
target_compile_definitions(budget_image PRIVATE FW_BUDGET_OPT="${FW_BUDGET_OPT}")
# Target options come after CMAKE_CXX_FLAGS_RELEASE (-O3) on the command line: the last -O wins.
target_compile_options(budget_image PRIVATE ${FW_BUDGET_OPT} -fstack-usage -fcallgraph-info=su
                       -fno-tree-loop-distribute-patterns)
target_link_options(budget_image PRIVATE
  -nostartfiles --specs=nano.specs
  -L${common} -T${board_linker_script}
  -Wl,-Map=$<TARGET_FILE_DIR:budget_image>/budget.map -Wl,--no-warn-rwx-segments)
add_custom_command(TARGET budget_image POST_BUILD
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/firmware/tools/memory_report.py
          --elf $<TARGET_FILE:budget_image> --nm arm-none-eabi-nm --readelf arm-none-eabi-readelf
          --flash-budget-kib ${FW_FLASH_BUDGET_KIB} --ram-budget-kib ${FW_RAM_BUDGET_KIB}
          --json $<TARGET_FILE_DIR:budget_image>/budget.memory.json
  COMMENT "budget.elf: memory report" VERBATIM)
