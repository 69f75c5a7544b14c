// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace hal {

/// Single-producer single-consumer byte ring between an interrupt handler and the main loop.
/// Lock-free: each side writes only its own index; N is a power of two so indices wrap freely.
template <std::size_t N>
class RingBuffer {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity must be a power of two");
  static_assert(N <= 65536, "indices are 16/32-bit");

 public:
  bool push(std::uint8_t b) {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= N) return false;
    data_[head % N] = b;
    head_.store(head + 1U, std::memory_order_release);
    return true;
  }
  bool pop(std::uint8_t& b) {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return false;
    b = data_[tail % N];
    tail_.store(tail + 1U, std::memory_order_release);
    return true;
  }
  std::size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }
  bool empty() const { return size() == 0U; }
  static constexpr std::size_t capacity() { return N; }

 private:
  std::array<std::uint8_t, N> data_{};
  std::atomic<std::uint32_t> head_{0};  // written by the producer only
  std::atomic<std::uint32_t> tail_{0};  // written by the consumer only
};

}  // namespace hal
