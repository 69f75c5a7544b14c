# SPDX-License-Identifier: MIT
# Bare-metal images: common start-up, faults and syscalls here; each board folder (<FC_BOARD>/)
# declares its backend, linker script and sources, and adds its images. Our own start-up and vector table (-nostartfiles), newlib-nano
# with our own syscalls (no heap), --gc-sections, a map file, and a memory report with budgets
# after every link (the link fails when a budget is exceeded).
# The portable board support headers (common/*.hpp: the board concept, the main loop, the console,
# the HIL session), declared on every build: host tests include them too. A target that includes
# the main loop links the application and the HIL link itself (every flight image does).
add_library(fw_board_support INTERFACE)
target_link_libraries(fw_board_support INTERFACE fw_text hal_interface fc_core)
if(FC_HOST)
  return()
endif()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(FW_TOOLS_DIR ${PROJECT_SOURCE_DIR}/firmware/tools)

# Budgets: the pixhawk4 image at most 256 KiB flash and 96 KiB static RAM, no heap.
set(FW_FLASH_BUDGET_KIB 256 CACHE STRING "Flash budget of a firmware image, KiB")
set(FW_RAM_BUDGET_KIB 96 CACHE STRING "Static RAM budget (data + bss + noinit, stack excluded), KiB")

add_library(fw_board_common OBJECT common/fault_entry.cpp common/syscalls.cpp common/self_test.cpp)
# An object library: the syscalls must be in the link before newlib, whatever the library order.
target_link_libraries(fw_board_common PUBLIC fw_board_support hal_cortex_m7 fc_params PRIVATE fc_warnings)

# The shared libraries every flight image links.
set(FW_SHARED_LIBS fw_app fw_hil fc_mavlink fc_rcac fc_failure fc_control fc_params)

# fw_board(BACKEND <hal library> LINKER_SCRIPT <file> SOURCES <board sources...> [QEMU_MACHINE <m>])
# A board folder declares itself with this, then adds its images with fw_add_image. The
# declaration is global so that the budget image and the firmware tests can use the same board.
function(fw_board)
  cmake_parse_arguments(B "" "BACKEND;LINKER_SCRIPT;QEMU_MACHINE" "SOURCES" ${ARGN})
  if(NOT B_BACKEND OR NOT B_LINKER_SCRIPT OR NOT B_SOURCES)
    message(FATAL_ERROR "fw_board: board ${FC_BOARD} must declare BACKEND, LINKER_SCRIPT and SOURCES")
  endif()
  list(TRANSFORM B_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set_property(GLOBAL PROPERTY FW_BOARD_BACKEND ${B_BACKEND})
  set_property(GLOBAL PROPERTY FW_BOARD_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/${B_LINKER_SCRIPT})
  set_property(GLOBAL PROPERTY FW_BOARD_SOURCES ${B_SOURCES})
  set_property(GLOBAL PROPERTY FW_BOARD_QEMU_MACHINE "${B_QEMU_MACHINE}")
endfunction()

# fw_add_image(<target> OUTPUT_NAME <name> SOURCES <...> [LIBS <...>]): one image of the declared
# board: its sources, backend and linker script, and the given main and libraries.
function(fw_add_image target)
  cmake_parse_arguments(I "" "OUTPUT_NAME" "SOURCES;LIBS" ${ARGN})
  get_property(backend GLOBAL PROPERTY FW_BOARD_BACKEND)
  get_property(linker_script GLOBAL PROPERTY FW_BOARD_LINKER_SCRIPT)
  get_property(board_sources GLOBAL PROPERTY FW_BOARD_SOURCES)
  set(common ${PROJECT_SOURCE_DIR}/firmware/boards/common)
  add_executable(${target} ${board_sources} ${I_SOURCES})
  # Every board's images in one place, build/<preset>/firmware/boards/ (tools and docs name it).
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${I_OUTPUT_NAME} SUFFIX ".elf"
                        RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/firmware/boards
                        LINK_DEPENDS "${linker_script};${common}/sections.ld")
  target_link_libraries(${target} PRIVATE ${backend} ${I_LIBS} fw_board_common fc_warnings)
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:fw_board_common>)
  # The startup copies .data with plain loops: keep GCC from turning them into memcpy calls.
  target_compile_options(${target} PRIVATE -fno-tree-loop-distribute-patterns)
  target_link_options(${target} PRIVATE
    -nostartfiles --specs=nano.specs
    -L${common} -T${linker_script}
    -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${I_OUTPUT_NAME}.map -Wl,--cref
    -Wl,--no-warn-rwx-segments)
  set(dir $<TARGET_FILE_DIR:${target}>)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${target}> ${dir}/${I_OUTPUT_NAME}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${target}> ${dir}/${I_OUTPUT_NAME}.hex
    COMMAND ${CMAKE_SIZE} --format=berkeley $<TARGET_FILE:${target}>
    COMMAND ${Python3_EXECUTABLE} ${FW_TOOLS_DIR}/memory_report.py
            --elf $<TARGET_FILE:${target}> --nm arm-none-eabi-nm --readelf arm-none-eabi-readelf
            --flash-budget-kib ${FW_FLASH_BUDGET_KIB} --ram-budget-kib ${FW_RAM_BUDGET_KIB}
            --json ${dir}/${I_OUTPUT_NAME}.memory.json
    COMMENT "${I_OUTPUT_NAME}: .bin, .hex, memory report"
    VERBATIM)
endfunction()

# The board: firmware/boards/<FC_BOARD>/ declares itself (fw_board) and its images.
add_subdirectory(${FC_BOARD})
