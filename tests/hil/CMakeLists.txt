# SPDX-License-Identifier: MIT
# MAVLink HIL tests: the simulator's endpoint against the firmware's main loop in-process
# (socketpair), the QEMU firmware-in-the-loop flight, and node-mavlink decoding what both send.
if(NOT FC_HOST OR NOT TARGET sim_hil)
  return()
endif()

fc_add_test(hil_loopback_test SOURCES hil_loopback_test.cpp LIBS sim_hil fw_hil fw_app fw_board_support TIMEOUT 600
            LABELS "hil")
target_compile_definitions(hil_loopback_test PRIVATE HIL_CAPTURE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(hil_loopback_test PROPERTIES FIXTURES_SETUP hil_capture)

# node-mavlink decodes the loopback flight's capture (both directions).
find_program(FC_NODE node)
set(hil_node_path ${PROJECT_SOURCE_DIR}/tests/interop/node_modules)
if(FC_NODE)
  add_test(NAME hil_interop_mavlink
           COMMAND ${FC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_hil_mavlink.cjs
                   ${CMAKE_CURRENT_BINARY_DIR}/hil_sent_by_sim.bin ${CMAKE_CURRENT_BINARY_DIR}/hil_sent_by_firmware.bin
                   20 70)
  set_tests_properties(hil_interop_mavlink PROPERTIES FIXTURES_REQUIRED hil_capture LABELS "hil;interop"
                       TIMEOUT 120 ENVIRONMENT "NODE_PATH=${hil_node_path}")
endif()

# Firmware in the loop: QEMU runs the qemu-m7 preset's image (another build tree) against fwsim hil.
set(FC_HIL_QEMU_IMAGE ${PROJECT_SOURCE_DIR}/build/qemu-m7/firmware/boards/mps2-an500.elf CACHE FILEPATH
    "mps2-an500.elf (qemu-m7 preset) flown by the HIL QEMU test")
set(FC_HIL_QEMU_PORT 14560 CACHE STRING "TCP port of the HIL QEMU test (4560 is left to a real simulator)")
find_program(FC_QEMU_SYSTEM_ARM qemu-system-arm)
add_test(NAME hil_qemu_flight
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_hil_qemu.sh "${FC_QEMU_SYSTEM_ARM}" ${FC_HIL_QEMU_IMAGE}
                 $<TARGET_FILE:fwsim> "${FC_NODE}" ${CMAKE_CURRENT_SOURCE_DIR}/check_hil_mavlink.cjs
                 ${CMAKE_CURRENT_BINARY_DIR}/qemu ${FC_HIL_QEMU_PORT} 5.0)
# Its cost is QEMU's: the CMSDK UART takes one byte per main-loop turn while the firmware polls,
# so each step wants QEMU's two threads and fwsim running at once. Beside the other sanitizer
# tests on a busy CI machine the flight did not end in 900 s (on a 2-core machine here, state-fed:
# 111 s beside the other tests, 169 s beside the sanitizer tests, 279 s beside five compilers; in
# sensor mode, the estimator running each step and each step 76 bytes shorter (no state): 146 s at a
# load average of 15). So it runs alone (both processors of `ctest -j2`), once per pipeline (label
# slow: not in the sanitizer preset, where hil_loopback_test covers fwsim's side), with a time-out
# for a machine several times slower.
set_tests_properties(hil_qemu_flight PROPERTIES LABELS "hil;qemu;firmware;slow" TIMEOUT 1500 PROCESSORS 2
                     SKIP_RETURN_CODE 77 ENVIRONMENT "NODE_PATH=${hil_node_path}")

# `fwsim hil` against a client that resets the connection, and one that stays silent.
add_test(NAME hil_bad_clients
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hil_bad_client_test.sh $<TARGET_FILE:fwsim> ${CMAKE_CURRENT_BINARY_DIR}/bad_clients)
set_tests_properties(hil_bad_clients PROPERTIES LABELS "hil" TIMEOUT 300)
