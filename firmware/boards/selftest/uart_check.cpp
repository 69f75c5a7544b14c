// SPDX-License-Identifier: MIT
// CMSDK UART0 (the MAVLink port of the QEMU board) both ways: the test harness feeds bytes on
// QEMU's serial stdin and expects them back. Runs when the command line has uart_expect=<bytes>.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/boards/common/self_test.hpp"
#include "firmware/boards/qemu-m7/mps2_board.hpp"

FW_SELF_TEST(uart0_receives_and_transmits) {
  fw::Mps2An500Board* board = fw::Mps2An500Board::active();
  if (!t.check(board != nullptr, "board constructed")) return;
  const std::string_view expect = board->option("uart_expect");
  if (expect.empty()) {
    t.write("    (no uart_expect= on the command line: UART0 check not run)\n");
    return;
  }
  std::array<std::uint8_t, 64> got{};
  std::size_t n = 0;
  // Host bytes arrive whenever QEMU's I/O loop runs: poll for up to 2 s of virtual time.
  const std::uint64_t give_up = board->clock().now_us() + 2'000'000U;
  while (n < expect.size() && n < got.size() && board->clock().now_us() < give_up) {
    n += board->telemetry().read(std::span{got}.subspan(n, 1));
  }
  const std::string_view received{reinterpret_cast<const char*>(got.data()), n};
  t.check(received == expect, "UART0 received the bytes the host sent");
  t.check(board->telemetry().dropped() == 0U, "no receive overrun");
  constexpr std::string_view kPrefix = "echo:";
  std::size_t sent = 0;
  for (std::string_view part : {kPrefix, received, std::string_view{"\n"}}) {
    sent += board->telemetry().write(
        std::span{reinterpret_cast<const std::uint8_t*>(part.data()), part.size()});
  }
  t.check(sent == kPrefix.size() + n + 1U, "UART0 accepted the whole reply");
}
