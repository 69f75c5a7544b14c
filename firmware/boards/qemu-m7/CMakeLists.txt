# SPDX-License-Identifier: MIT
# QEMU mps2-an500 (Cortex-M7): the flight image mps2-an500.elf and the test images that the
# firmware tests (tests/firmware) and the budget image (firmware/budget) run in QEMU.
fw_board(BACKEND hal_mps2 LINKER_SCRIPT memory-mps2-an500.ld SOURCES vectors.cpp mps2_board.cpp
         QEMU_MACHINE mps2-an500)

fw_add_image(firmware OUTPUT_NAME mps2-an500 SOURCES main.cpp LIBS ${FW_SHARED_LIBS})

# Self-test image: every FW_SELF_TEST in ../selftest/*.cpp.
file(GLOB selftest_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../selftest/*.cpp)
fw_add_image(selftest OUTPUT_NAME selftest
  SOURCES selftest_main.cpp ${selftest_sources} LIBS ${FW_SHARED_LIBS})

# Watchdog image: the flight main loop hung on purpose; the watchdog must reset it (tests/firmware).
fw_add_image(watchdogtest OUTPUT_NAME watchdogtest SOURCES watchdog_test_main.cpp LIBS ${FW_SHARED_LIBS})

# Fault image: triggers the fault named on the command line; tests check the exit code.
fw_add_image(faulttest OUTPUT_NAME faulttest SOURCES faulttest_main.cpp)

# Estimator cost image: fc::Ekf on a sensor stream produced in the image, instructions per tick
# and per fusion group (tests/firmware: firmware_ekf_cost; shared/estimation/README.md).
fw_add_image(ekfbench OUTPUT_NAME ekfbench SOURCES ekfbench_main.cpp LIBS fc_estimation)
