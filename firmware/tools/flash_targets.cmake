# SPDX-License-Identifier: MIT
# Flash targets for an image (pixhawk4):
#   flash-openocd  SWD through OpenOCD (FW_OPENOCD_INTERFACE = stlink | cmsis-dap)
#   upload         PX4 bootloader over a serial port (FW_UPLOAD_PORT, e.g. /dev/ttyACM0)
# Neither tool needs to be installed to build; the targets fail with a clear message when run
# without them.
set(FW_OPENOCD_INTERFACE "stlink" CACHE STRING "OpenOCD debug adapter: stlink | cmsis-dap")
set_property(CACHE FW_OPENOCD_INTERFACE PROPERTY STRINGS stlink cmsis-dap)
set(FW_UPLOAD_PORT "/dev/ttyACM0" CACHE STRING "Serial port of the PX4 bootloader")
set(FW_UPLOAD_BAUD "115200" CACHE STRING "Baud rate for the PX4 bootloader (USB CDC ignores it)")

function(fw_add_flash_targets target name)
  set(openocd_dir ${PROJECT_SOURCE_DIR}/firmware/tools/openocd)
  find_program(OPENOCD_EXECUTABLE openocd)
  if(NOT OPENOCD_EXECUTABLE)
    set(OPENOCD_EXECUTABLE openocd)  # resolved at run time; the build does not need it
  endif()
  add_custom_target(flash-openocd
    COMMAND ${OPENOCD_EXECUTABLE} -s ${openocd_dir}
            -f interface-${FW_OPENOCD_INTERFACE}.cfg -f pixhawk4.cfg
            -c "program $<TARGET_FILE:${target}> verify reset exit"
    DEPENDS ${target}
    COMMENT "Flashing ${name}.elf over SWD (${FW_OPENOCD_INTERFACE}) with OpenOCD"
    USES_TERMINAL VERBATIM)
  add_custom_target(upload
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/firmware/tools/px_uploader.py
            --port ${FW_UPLOAD_PORT} --baud ${FW_UPLOAD_BAUD} $<TARGET_FILE_DIR:${target}>/${name}.px4
    DEPENDS ${target}
    COMMENT "Uploading ${name}.px4 through the PX4 bootloader on ${FW_UPLOAD_PORT}"
    USES_TERMINAL VERBATIM)
endfunction()
