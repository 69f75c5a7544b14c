// SPDX-License-Identifier: MIT
// Pixhawk 4 flight image: construct the board, run the (shared) main loop; it never returns.
#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/main_loop.hpp"
#include "firmware/boards/pixhawk4/pixhawk4_board.hpp"

int fw::app_main() {
  static Pixhawk4Board board;  // static: lives for the whole run, off the stack
  board.start_watchdog();      // the main loop kicks it every period
  run_main_loop(board);
  return 0;  // not reached: keep_running() is always true on hardware
}
