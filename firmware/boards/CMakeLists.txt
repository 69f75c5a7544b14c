# SPDX-License-Identifier: MIT
# Bare-metal images per FC_BOARD: pixhawk4 -> fmu-v5.elf (+ .bin .hex .px4), qemu-m7 ->
# mps2-an500.elf, selftest.elf, watchdogtest.elf and faulttest.elf. Our own start-up and vector table (-nostartfiles), newlib-nano
# with our own syscalls (no heap), --gc-sections, a map file, and a memory report with budgets
# after every link (the link fails when a budget is exceeded).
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
target_link_libraries(fw_board_common PUBLIC hal_interface fc_core fc_params PRIVATE fc_warnings)

# Shared libraries the images link when they exist (others are still being written).
# FW_IMAGE_LIBS narrows the list (e.g. "fc_params" while another library does not build yet).
set(FW_IMAGE_LIBS "fw_app;fw_hil;fc_mavlink;fc_rcac;fc_failure;fc_control;fc_params" CACHE STRING
    "Shared libraries linked into the images when they exist")
set(FW_SHARED_LIBS)
foreach(lib ${FW_IMAGE_LIBS})
  if(TARGET ${lib})
    list(APPEND FW_SHARED_LIBS ${lib})
  endif()
endforeach()

if(NOT "fc_control" IN_LIST FW_SHARED_LIBS)
  message(FATAL_ERROR "firmware: the images need fc_control (FW_IMAGE_LIBS='${FW_IMAGE_LIBS}')")
endif()

# fw_add_image(<target> OUTPUT_NAME <name> LINKER_SCRIPT <file> SOURCES <...> LIBS <...>)
function(fw_add_image target)
  cmake_parse_arguments(I "" "OUTPUT_NAME;LINKER_SCRIPT" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${I_SOURCES})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${I_OUTPUT_NAME} SUFFIX ".elf"
                        LINK_DEPENDS "${I_LINKER_SCRIPT};${CMAKE_CURRENT_SOURCE_DIR}/common/sections.ld")
  target_link_libraries(${target} PRIVATE ${I_LIBS} fw_board_common fc_warnings)
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:fw_board_common>)
  # The startup copies .data with plain loops: keep GCC from turning them into memcpy calls.
  target_compile_options(${target} PRIVATE -fno-tree-loop-distribute-patterns)
  target_link_options(${target} PRIVATE
    -nostartfiles --specs=nano.specs
    -L${CMAKE_CURRENT_SOURCE_DIR}/common -T${I_LINKER_SCRIPT}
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

if(FC_BOARD STREQUAL "pixhawk4")
  fw_add_image(firmware OUTPUT_NAME fmu-v5
    LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/pixhawk4/memory-pixhawk4.ld
    SOURCES pixhawk4/vectors.cpp pixhawk4/pixhawk4_board.cpp pixhawk4/main.cpp
    LIBS hal_stm32f7 ${FW_SHARED_LIBS})
  # PX4 bootloader image (board id 50) next to the .bin.
  add_custom_command(TARGET firmware POST_BUILD
    COMMAND ${Python3_EXECUTABLE} ${FW_TOOLS_DIR}/px_mkfw.py
            --image $<TARGET_FILE_DIR:firmware>/fmu-v5.bin --board-id 50 --board-revision 0
            --image-maxsize 2064384 --description "fwfail ${PROJECT_VERSION} for Pixhawk 4 (FMUv5)"
            --version ${PROJECT_VERSION} --output $<TARGET_FILE_DIR:firmware>/fmu-v5.px4
    COMMENT "fmu-v5.px4" VERBATIM)
  include(${PROJECT_SOURCE_DIR}/firmware/tools/flash_targets.cmake)
  fw_add_flash_targets(firmware fmu-v5)
elseif(FC_BOARD STREQUAL "qemu-m7")
  set(mps2_sources qemu-m7/vectors.cpp qemu-m7/mps2_board.cpp)
  fw_add_image(firmware OUTPUT_NAME mps2-an500
    LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/qemu-m7/memory-mps2-an500.ld
    SOURCES ${mps2_sources} qemu-m7/main.cpp
    LIBS hal_mps2 ${FW_SHARED_LIBS})

  # Self-test image: every FW_SELF_TEST in selftest/*.cpp and in FW_SELF_TEST_SOURCES (appended by
  # other directories with set_property(GLOBAL APPEND PROPERTY FW_SELF_TEST_SOURCES <file>)).
  file(GLOB selftest_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/selftest/*.cpp)
  # A check of a library that is not linked (not written yet, or left out) is left out with it.
  if(NOT "fc_failure" IN_LIST FW_SHARED_LIBS)
    list(FILTER selftest_sources EXCLUDE REGEX "/failure_[^/]*\\.cpp$")
  endif()
  get_property(extra_selftest_sources GLOBAL PROPERTY FW_SELF_TEST_SOURCES)
  fw_add_image(selftest OUTPUT_NAME selftest
    LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/qemu-m7/memory-mps2-an500.ld
    SOURCES ${mps2_sources} qemu-m7/selftest_main.cpp ${selftest_sources} ${extra_selftest_sources}
    LIBS hal_mps2 ${FW_SHARED_LIBS})

  # Watchdog image: the flight main loop hung on purpose; the watchdog must reset it (tests/firmware).
  fw_add_image(watchdogtest OUTPUT_NAME watchdogtest
    LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/qemu-m7/memory-mps2-an500.ld
    SOURCES ${mps2_sources} qemu-m7/watchdog_test_main.cpp
    LIBS hal_mps2 ${FW_SHARED_LIBS})

  # Fault image: triggers the fault named on the command line; tests check the exit code.
  fw_add_image(faulttest OUTPUT_NAME faulttest
    LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/qemu-m7/memory-mps2-an500.ld
    SOURCES ${mps2_sources} qemu-m7/faulttest_main.cpp
    LIBS hal_mps2)
endif()
