// SPDX-License-Identifier: MIT
// Watchdog test image for QEMU: the flight image's main loop on the mps2-an500 board, made to hang
// after `hang_at=N` periods (default 100). The first boot measures the gaps between kicks, then
// hangs; the watchdog's NMI records the cause, its reset restarts the image, and the second boot,
// seeing "reset cause: watchdog", exits 0. Exit 1: no reset within 10 timeouts of the hang, or a
// gap between kicks that leaves less than the margin (kGapMargin) to the timeout; 2: bad option.
#include <charconv>
#include <cstdint>
#include <string_view>

#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/common/main_loop.hpp"
#include "firmware/boards/common/watchdog_timeout.hpp"
#include "firmware/boards/qemu-m7/mps2_board.hpp"
#include "firmware/text/text_buffer.hpp"
#include "hal/cortex_m7/cortex_m7.hpp"
#include "hal/mps2/semihosting.hpp"

namespace {

/// The longest gap between kicks (and from the start to the first) must be at most this fraction
/// of the timeout; the CMSDK watchdog already warns (NMI) at half of it.
constexpr std::uint32_t kGapMargin = 4;

/// Virtual microseconds from the CMSDK timer (the cost counter, 1 count per ns under -icount
/// shift=0), which runs on the same virtual clock as the watchdog. The board clock (SysTick) is not
/// used for this: in QEMU 7.2 it advances half as fast while the core sleeps in WFI (README.md).
std::uint64_t virtual_us(std::uint32_t from_ns, std::uint32_t to_ns) {
  return (to_ns - from_ns) / 1000U;
}

/// The real board, with its kicks timed and its loop stopped dead at loop `hang_at`.
class HangingBoard : public fw::Mps2An500Board {
 public:
  void start_watchdog() {
    Mps2An500Board::start_watchdog();
    start_ns_ = last_kick_ns_ = cycles().count();
    start_clock_us_ = clock().now_us();
  }
  void kick_watchdog() {
    const std::uint32_t now = cycles().count();
    if (virtual_us(last_kick_ns_, now) > longest_gap_us_)
      longest_gap_us_ = virtual_us(last_kick_ns_, now);
    last_kick_ns_ = now;
    ++kicks_;
    Mps2An500Board::kick_watchdog();
  }
  bool keep_running(std::uint64_t loops) {
    if (loops == hang_at_) hang();
    return Mps2An500Board::keep_running(loops);
  }
  std::uint64_t hang_at_ = 100;

 private:
  void hang() {
    fw::TextBuffer<300> line;
    line << "watchdog test: ";
    line.dec(kicks_) << " kicks in ";
    line.dec(virtual_us(start_ns_, cycles().count())) << " us (board clock: ";
    line.dec(clock().now_us() - start_clock_us_) << " us), longest gap ";
    line.dec(longest_gap_us_) << " us, timeout ";
    line.dec(Watchdog::kTimeoutUs) << " us; the main loop hangs now\n";
    console().write(line.view());
    if (longest_gap_us_ * kGapMargin > Watchdog::kTimeoutUs) {
      console().write("watchdog test: FAIL: a gap between kicks leaves less than the margin\n");
      hal::mps2::semihosting::exit(1);
    }
    // The loop waits for an event that never comes: interrupts stay on (SysTick runs), only the
    // kicks stop. Waiting in WFI rather than spinning lets QEMU (sleep=off) jump virtual time to
    // the next interrupt, so the hang costs little host time; the watchdog counts either way.
    const std::uint32_t hang_ns = cycles().count();
    while (virtual_us(hang_ns, cycles().count()) < 10U * std::uint64_t{Watchdog::kTimeoutUs}) {
      hal::cm7::wait_for_interrupt();
    }
    console().write("watchdog test: FAIL: no watchdog reset within 10 timeouts of the hang\n");
    hal::mps2::semihosting::exit(1);
  }
  std::uint32_t start_ns_ = 0;
  std::uint32_t last_kick_ns_ = 0;
  std::uint64_t start_clock_us_ = 0;
  std::uint64_t longest_gap_us_ = 0;
  std::uint64_t kicks_ = 0;
};
static_assert(fw::Board<HangingBoard>);

}  // namespace

int fw::app_main() {
  static HangingBoard board;
  if (board.reset_cause() == hal::ResetCause::Watchdog) {
    // What the hardware itself still shows after the reset (QEMU: nothing; the no-init record is
    // what told the board).
    namespace wd = hal::mps2::cmsdk_watchdog;
    fw::TextBuffer<160> line;
    line << "watchdog test: after the reset CTRL=";
    line.hex(wd::CTRL::read()) << " RIS=";
    line.hex(wd::RIS::read()) << "\nwatchdog test: PASS: the watchdog reset the hung main loop\n";
    board.console().write(line.view());
    return 0;
  }
  if (const std::string_view v = board.option("hang_at"); !v.empty()) {
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), board.hang_at_);
    if (ec != std::errc{} || end != v.data() + v.size()) {
      board.console().write(
          "watchdog test: bad option hang_at (expected a non-negative integer)\n");
      return 2;
    }
  }
  board.start_watchdog();
  (void)run_main_loop(board);
  board.console().write("watchdog test: FAIL: the main loop ended before hang_at\n");
  return 1;
}
