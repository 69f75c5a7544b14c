// SPDX-License-Identifier: MIT
// mps2-an500 flight image: construct the board, run the (shared) main loop.
#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/main_loop.hpp"
#include "firmware/boards/common/stack_watermark.hpp"
#include "firmware/boards/common/syscalls.hpp"
#include "firmware/boards/qemu-m7/mps2_board.hpp"
#include "firmware/text/text_buffer.hpp"

int fw::app_main() {
  static Mps2An500Board board;  // static: the board outlives everything and keeps off the stack
  board.start_watchdog();       // the main loop kicks it every period
  const MainLoopStats stats = run_main_loop(board);
  TextBuffer<200> line;
  line << "mps2-an500: stopped after ";
  line.dec(stats.loops) << " loops, overruns=";
  line.dec(stats.overruns) << " max_cost=";
  line.dec(stats.max_cost) << " instructions, heap_requests=";
  line.dec(heap_requests()) << " stack_used=";
  line.dec(stack_used_bytes()) << "/";
  line.dec(stack_reserved_bytes()) << " B\n";
  board.console().write(line.view());
  return heap_requests() == 0U ? 0 : 1;
}
