# SPDX-License-Identifier: MIT
# Firmware tests. qemu-m7 preset: images run in QEMU mps2-an500, judged by the semihosting exit code.
# host preset: the image tools (.px4 writer, PX4-bootloader uploader against a simulated bootloader).
find_package(Python3 COMPONENTS Interpreter)
set(FW_TOOLS_DIR ${PROJECT_SOURCE_DIR}/firmware/tools)

# On a board QEMU emulates (its fw_board declares QEMU_MACHINE): the images run in QEMU.
get_property(qemu_machine GLOBAL PROPERTY FW_BOARD_QEMU_MACHINE)
if(qemu_machine)
  find_program(QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)

  # fw_add_qemu_test(<name> IMAGE <target> [APPEND <cmdline>] [EXPECT <code>] [OUTPUT <regex>])
  # (also used by tests/budget)
  function(fw_add_qemu_test name)
    cmake_parse_arguments(Q "" "IMAGE;APPEND;EXPECT;OUTPUT;TIMEOUT;SERIAL_INPUT" "" ${ARGN})
    set(run ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DMACHINE=${qemu_machine})
    set(script ${PROJECT_SOURCE_DIR}/tests/firmware/run_qemu.cmake)
    set(defs -DIMAGE=$<TARGET_FILE:${Q_IMAGE}>)
    if(DEFINED Q_APPEND)
      list(APPEND defs "-DAPPEND=${Q_APPEND}")
    endif()
    if(DEFINED Q_EXPECT)
      list(APPEND defs -DEXPECT=${Q_EXPECT})
    endif()
    if(DEFINED Q_OUTPUT)
      list(APPEND defs "-DEXPECT_OUTPUT=${Q_OUTPUT}")
    endif()
    if(DEFINED Q_SERIAL_INPUT)
      list(APPEND defs -DSERIAL_INPUT=${Q_SERIAL_INPUT})
    endif()
    if(NOT Q_TIMEOUT)
      set(Q_TIMEOUT 60)
    endif()
    add_test(NAME ${name} COMMAND ${run} ${defs} -P ${script})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${Q_TIMEOUT} LABELS "firmware;qemu")
  endfunction()

  # The self-test with UART0 on stdio: "ping-fwfail" goes in, "echo:ping-fwfail" must come out.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/uart0_input.txt "ping-fwfail")
  fw_add_qemu_test(firmware_selftest IMAGE selftest APPEND "uart_expect=ping-fwfail"
                   SERIAL_INPUT ${CMAKE_CURRENT_BINARY_DIR}/uart0_input.txt
                   OUTPUT "echo:ping-fwfail.*self-test: [0-9]+/[0-9]+ passed|self-test: [0-9]+/[0-9]+ passed.*echo:ping-fwfail")
  fw_add_qemu_test(firmware_main_loop IMAGE firmware APPEND "loops=500"
                   OUTPUT "reset cause: power-on, boot 1.*mps2-an500: configuration: failure table ok, RCAC ok.*stopped after 500 loops, overruns=0 .* heap_requests=0 stack_used=[0-9]+/16384 B")
  fw_add_qemu_test(firmware_bad_option IMAGE firmware APPEND "loops=abc" EXPECT 2 OUTPUT "bad option loops=abc")
  # The HIL link goes silent after 100 lock-step states: safe outputs and the loss logged (console,
  # STATUSTEXT). About 20 s: the firmware polls through 0.5 s of its instruction clock.
  add_test(NAME firmware_hil_silence
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hil_silence_test.py ${QEMU_SYSTEM_ARM}
                   $<TARGET_FILE:firmware>)
  set_tests_properties(firmware_hil_silence PROPERTIES TIMEOUT 300 LABELS "firmware;qemu")
  # A node-mavlink ground station runs QGroundControl's sequence against the image (parameters,
  # the Hilbert mission up and down, modes) and a short lock-stepped HIL flight in which its
  # heartbeats stop: data-link loss, return, then Mission again by MAV_CMD_DO_SET_MODE.
  find_program(FC_NODE node)
  find_program(FW_FWSIM_FOR_PLAN fwsim PATHS ${PROJECT_SOURCE_DIR}/build/host/sim NO_DEFAULT_PATH)
  if(FC_NODE AND FW_FWSIM_FOR_PLAN)
    add_test(NAME firmware_gcs_session
             COMMAND ${FC_NODE} ${PROJECT_SOURCE_DIR}/tests/interop/gcs_session.cjs ${QEMU_SYSTEM_ARM}
                     $<TARGET_FILE:firmware> ${FW_FWSIM_FOR_PLAN} ${CMAKE_CURRENT_BINARY_DIR}/gcs_session)
    set_tests_properties(firmware_gcs_session PROPERTIES TIMEOUT 900 LABELS "firmware;qemu;interop"
                         ENVIRONMENT "NODE_PATH=${PROJECT_SOURCE_DIR}/tests/interop/node_modules")
  else()
    message(STATUS "firmware_gcs_session not added: needs node and the host preset's fwsim (build/host/sim/fwsim)")
  endif()
  # Fault handlers exit with 100 + fw::FaultKind (firmware/boards/common/fault.hpp).
  fw_add_qemu_test(firmware_fault_div0 IMAGE faulttest APPEND "fault=div0" EXPECT 106 OUTPUT "cfsr=0x02000000")
  fw_add_qemu_test(firmware_fault_undef IMAGE faulttest APPEND "fault=undef" EXPECT 105 OUTPUT "cfsr=0x00010000")
  fw_add_qemu_test(firmware_fault_bus IMAGE faulttest APPEND "fault=bus" EXPECT 104 OUTPUT "bfar=0x50000000")
  fw_add_qemu_test(firmware_fault_hard IMAGE faulttest APPEND "fault=hard" EXPECT 102 OUTPUT "hfsr=0x40000000")
  fw_add_qemu_test(firmware_fault_none IMAGE faulttest APPEND "fault=none" EXPECT 0)
  # The estimator's cost on the Cortex-M7 (shared/estimation/README.md): instructions per tick and
  # per kind of tick (prediction, each fusion group) on a sensor stream produced in the image;
  # about 3 s. Report mode: the filter
  # must work (aligned, no reset, every group fused); the gates are the documented command's.
  fw_add_qemu_test(firmware_ekf_cost IMAGE ekfbench APPEND "mode=report" TIMEOUT 60
                   OUTPUT "ekf group=gps_vel count=[0-9]+ .*ekf group=mag_xy count=[0-9]+ .*ekf group=predict count=[0-9]+ mean=[0-9]+ max=[0-9]+ px4=11142.*ekf tick count=[0-9]+ mean=[0-9]+ max=[0-9]+ gate_mean=12000 gate_max=15000 .*valid=1 resets=0")
  # Recursion until the main stack runs into its MPU guard (256 B at 0x20000000): MemManage,
  # reported from the fault stack as a stack overflow (108), the stack pointer in the guard.
  fw_add_qemu_test(firmware_fault_stack_overflow IMAGE faulttest APPEND "fault=stack" EXPECT 108
                   OUTPUT "FAULT stack overflow: the main stack hit its MPU guard .MSTKERR, .*FAULT kind=8 sp=0x200000[0-9a-f][0-9a-f] ")
  # The flight main loop hung on purpose after 100 periods: the CMSDK watchdog's NMI records the
  # cause, its reset reboots the image, and the second boot reports it and exits 0.
  fw_add_qemu_test(firmware_watchdog_reset IMAGE watchdogtest TIMEOUT 30
                   OUTPUT "reset cause: power-on, boot 1.*100 kicks.*watchdog expired once.*reset cause: watchdog .the main loop hung at pc=0x[0-9a-f]+., boot 2.*PASS")
  fw_add_qemu_test(firmware_watchdog_bad_option IMAGE watchdogtest APPEND "hang_at=x" EXPECT 2
                   OUTPUT "bad option hang_at")

  # Budgets, checked again as a test (the link already fails when one is exceeded).
  foreach(image firmware selftest)
    add_test(NAME firmware_memory_budget_${image}
             COMMAND ${Python3_EXECUTABLE} ${FW_TOOLS_DIR}/memory_report.py --elf $<TARGET_FILE:${image}>
                     --flash-budget-kib 256 --ram-budget-kib 96)
    set_tests_properties(firmware_memory_budget_${image} PROPERTIES LABELS "firmware;budget")
  endforeach()
  # The budget check must be able to fail: the same image against a 1 KiB flash budget.
  add_test(NAME firmware_memory_budget_canary
           COMMAND ${Python3_EXECUTABLE} ${FW_TOOLS_DIR}/memory_report.py --elf $<TARGET_FILE:firmware>
                   --flash-budget-kib 1 --ram-budget-kib 96)
  set_tests_properties(firmware_memory_budget_canary PROPERTIES WILL_FAIL ON LABELS "firmware;budget")
endif()

# Host unit tests of the portable pieces of the board code (they sit beside that code).
fc_add_test(board_console_test SOURCES ${PROJECT_SOURCE_DIR}/firmware/boards/common/board_console_test.cpp
            LIBS fw_board_support fw_hil fw_app hal_interface)

if(FC_HOST AND Python3_Interpreter_FOUND)
  add_test(NAME firmware_tools_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/firmware_tools_test.py
                   --tools ${FW_TOOLS_DIR})
  set_tests_properties(firmware_tools_test PROPERTIES TIMEOUT 120 LABELS "unit;firmware")
endif()
