# SPDX-License-Identifier: MIT
# Timing and memory budget tests.
find_package(Python3 COMPONENTS Interpreter)

get_property(qemu_machine GLOBAL PROPERTY FW_BOARD_QEMU_MACHINE)
if(qemu_machine)
  # Worst-case stack per task from -fstack-usage and the call graph, against the 16 KiB main stack
  # of memory-mps2-an500.ld / memory-pixhawk4.ld (__stack_size).
  set(stack_cmd ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/firmware/budget/stack_report.py
                --ci-dir ${CMAKE_BINARY_DIR}/firmware/budget)
  add_test(NAME budget_stack COMMAND ${stack_cmd} --reserved-bytes 16384)
  # The check must be able to fail: the same graph against a 256-byte stack.
  add_test(NAME budget_stack_canary COMMAND ${stack_cmd} --reserved-bytes 256)
  set_tests_properties(budget_stack budget_stack_canary PROPERTIES LABELS "firmware;budget")
  set_tests_properties(budget_stack_canary PROPERTIES WILL_FAIL ON)
  # Flash and static RAM of the budget image: the boards' memory report (as for the other images).
  add_test(NAME budget_image_memory
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/firmware/tools/memory_report.py
                   --elf $<TARGET_FILE:budget_image> --flash-budget-kib 256 --ram-budget-kib 96)
  set_tests_properties(budget_image_memory PROPERTIES LABELS "firmware;budget")
  # Bad input is refused with the input named (exit 2), before anything is measured.
  fw_add_qemu_test(budget_image_no_trace IMAGE budget_image EXPECT 2 OUTPUT "budget: option trace: missing")
  fw_add_qemu_test(budget_image_bad_trace IMAGE budget_image APPEND "trace=/nonexistent/trace.bin" EXPECT 2
                   OUTPUT "budget: /nonexistent/trace.bin: cannot open")
endif()

if(FC_HOST)
  # The worst case over a real flight: host records, the qemu-m7 image replays (host tests run after
  # every preset is built, see toolchain/test). Skipped (77) when the image has not been built.
  set(FW_BUDGET_IMAGE ${PROJECT_SOURCE_DIR}/build/qemu-m7/firmware/budget/budget.elf CACHE FILEPATH
      "Budget image (qemu-m7 build) replayed by the budget_flight test")
  find_program(QEMU_SYSTEM_ARM qemu-system-arm)
  if(QEMU_SYSTEM_ARM)
    add_test(NAME budget_flight
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_budget.sh $<TARGET_FILE:fwsim> ${QEMU_SYSTEM_ARM}
                     ${FW_BUDGET_IMAGE} ${CMAKE_CURRENT_BINARY_DIR}/flight)
    set_tests_properties(budget_flight PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                                                  LABELS "budget;qemu")
  endif()
endif()
