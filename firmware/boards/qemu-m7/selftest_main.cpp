// SPDX-License-Identifier: MIT
// Self-test image for QEMU: runs every FW_SELF_TEST check on the target, exits 0 when all pass,
// 1 otherwise (a fault exits with 100 + its kind).
#include <string_view>

#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/self_test.hpp"
#include "firmware/boards/qemu-m7/mps2_board.hpp"
#include "hal/mps2/semihosting.hpp"

int fw::app_main() {
  static Mps2An500Board board;  // clock running, so checks can measure time and cost
  hal::mps2::semihosting::write("mps2-an500 self-test\n");
  const std::uint32_t failed =
      run_self_tests([](std::string_view s) { hal::mps2::semihosting::write(s); });
  return failed == 0U ? 0 : 1;
}
