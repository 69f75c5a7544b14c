// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fw {
/// How many times library code asked for heap memory (always refused). Must stay 0.
std::uint32_t heap_requests();
}  // namespace fw

/// Implemented by each board: QEMU exits with the status through semihosting, hardware resets.
extern "C" [[noreturn]] void fw_board_exit(int status);
