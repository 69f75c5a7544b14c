// SPDX-License-Identifier: MIT
// The board clock and cycle counter on the target (QEMU: SysTick; -icount shift=0 makes 1 insn = 1
// ns).
#include <cstdint>

#include "firmware/boards/common/self_test.hpp"
#include "firmware/boards/qemu-m7/mps2_board.hpp"

FW_SELF_TEST(clock_advances_monotonically) {
  auto& clock = fw::Mps2An500Board::clock_instance();
  // Sample across many SysTick wraps (20 ms): the wrap-versus-interrupt race must never show.
  std::uint64_t previous = clock.now_us();
  const std::uint64_t stop = previous + 20'000U;
  std::uint32_t decreases = 0;
  std::uint64_t worst_jump = 0;
  while (previous < stop) {
    const std::uint64_t now = clock.now_us();
    if (now < previous) ++decreases;
    if (now > previous && now - previous > worst_jump) worst_jump = now - previous;
    previous = now;
  }
  if (!t.check(decreases == 0U && worst_jump < 100U, "now_us never decreases nor jumps")) {
    fw::TextBuffer<96> line;
    line << "    decreases=";
    line.dec(decreases) << " worst forward jump us=";
    line.dec(worst_jump) << "\n";
    t.write(line.view());
  }
  const std::uint64_t start = clock.now_us();
  while (clock.now_us() < start + 3000U) {
  }
  const std::uint64_t end = clock.now_us();
  if (!t.check(end >= start + 3000U, "clock passes 3 ms (SysTick interrupt counting)")) {
    fw::TextBuffer<96> line;
    line << "    start=";
    line.dec(start) << " end=";
    line.dec(end) << "\n";
    t.write(line.view());
  }
}

namespace {

/// Instructions a loop of `iterations` x `subs; bne` costs, measured by `counter`.
template <class Counter>
std::uint32_t loop_cost(const Counter& counter, std::uint32_t iterations) {
  std::uint32_t n = iterations;
  const std::uint32_t before = counter.count();
  asm volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(n)
      :
      : "cc");
  return counter.count() - before;
}

}  // namespace

FW_SELF_TEST(cycle_counter_counts_instructions) {
  // A loop of N iterations of `subs; bne` retires 2N instructions (+ a few around it). Under
  // -icount shift=0 both counters (SysTick, and the CMSDK timer the perf counters read) must
  // report that, to within one count of instructions.
  constexpr std::uint32_t kIterations = 100'000;
  const std::uint32_t expected = 2U * kIterations;
  const std::uint32_t slack = 2U * hal::mps2::an500::kNsPerTick + 200U;
  const std::uint32_t systick = loop_cost(fw::Mps2An500Board::clock_instance(), kIterations);
  t.check(systick + slack >= expected && systick <= expected + slack,
          "SysTick: 2 instructions per iteration counted");
  const std::uint32_t timer = loop_cost(fw::Mps2An500Board::kCostCounter, kIterations);
  t.check(timer + slack >= expected && timer <= expected + slack,
          "CMSDK timer: 2 instructions per iteration counted");
}
