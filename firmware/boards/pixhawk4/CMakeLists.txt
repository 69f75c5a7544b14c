# SPDX-License-Identifier: MIT
# Pixhawk 4 (FMUv5, STM32F765): fmu-v5.elf, .bin, .hex and the PX4 bootloader's .px4 (board id 50).
fw_board(BACKEND hal_stm32f7 LINKER_SCRIPT memory-pixhawk4.ld SOURCES vectors.cpp pixhawk4_board.cpp)

fw_add_image(firmware OUTPUT_NAME fmu-v5 SOURCES main.cpp LIBS ${FW_SHARED_LIBS})
add_custom_command(TARGET firmware POST_BUILD
  COMMAND ${Python3_EXECUTABLE} ${FW_TOOLS_DIR}/px_mkfw.py
          --image $<TARGET_FILE_DIR:firmware>/fmu-v5.bin --board-id 50 --board-revision 0
          --image-maxsize 2064384 --description "fwfail ${PROJECT_VERSION} for Pixhawk 4 (FMUv5)"
          --version ${PROJECT_VERSION} --output $<TARGET_FILE_DIR:firmware>/fmu-v5.px4
  COMMENT "fmu-v5.px4" VERBATIM)
include(${PROJECT_SOURCE_DIR}/firmware/tools/flash_targets.cmake)
fw_add_flash_targets(firmware fmu-v5)
