# SPDX-License-Identifier: MIT
# Runs one image in QEMU (the board's machine, e.g. mps2-an500) and judges it by the semihosting
# exit code.
#   cmake -DQEMU=... -DMACHINE=mps2-an500 -DIMAGE=x.elf [-DAPPEND="k=v ..."] [-DEXPECT=0] [-DEXPECT_OUTPUT=regex]
#         [-DSERIAL_INPUT=file] -P run_qemu.cmake
# SERIAL_INPUT: UART0 is QEMU's stdio, fed from the file; its output joins the semihosting output.
# Time is counted in instructions (-icount shift=0, sleep=off): every run is identical.
if(NOT DEFINED MACHINE OR NOT DEFINED IMAGE)
  message(FATAL_ERROR "run_qemu: -DMACHINE=<qemu machine> and -DIMAGE=<elf> are required")
endif()
if(NOT DEFINED EXPECT)
  set(EXPECT 0)
endif()
if(NOT EXISTS "${IMAGE}")
  message(FATAL_ERROR "run_qemu: image ${IMAGE} does not exist (build the qemu-m7 preset first)")
endif()
if(DEFINED SERIAL_INPUT)
  set(serial -display none -serial stdio)
  set(input INPUT_FILE ${SERIAL_INPUT})
else()
  set(serial -nographic -serial null)
  set(input)
endif()
set(args -M ${MACHINE} -cpu cortex-m7 ${serial} -monitor none
         -semihosting-config enable=on,target=native -icount shift=0,align=off,sleep=off
         -d unimp,guest_errors -kernel ${IMAGE})
if(DEFINED APPEND)
  list(APPEND args -append "${APPEND}")
endif()
execute_process(COMMAND ${QEMU} ${args} ${input} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc STREQUAL "${EXPECT}")
  message(FATAL_ERROR "run_qemu: ${IMAGE} ${APPEND}: exit code ${rc}, expected ${EXPECT}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT "${out}${err}" MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "run_qemu: ${IMAGE} ${APPEND}: output does not match '${EXPECT_OUTPUT}'")
endif()
