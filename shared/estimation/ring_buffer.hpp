// SPDX-License-Identifier: MIT
#pragma once
// A fixed-capacity FIFO of samples (no heap): the estimator's delayed-horizon IMU/output buffer
// and its observation queues. Pushing into a full buffer drops the oldest sample.
#include <array>
#include <cstddef>

namespace fc {

template <typename T, std::size_t N>
class RingBuffer {
  static_assert(N > 0, "a ring buffer holds at least one sample");

 public:
  static constexpr std::size_t capacity() { return N; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }
  void clear() { head_ = size_ = 0; }

  /// Appends `v` as the newest sample; returns false when the oldest one was dropped for it.
  bool push(const T& v) {
    const bool dropped = full();
    data_[(head_ + size_) % N] = v;
    if (dropped) {
      head_ = (head_ + 1) % N;
    } else {
      ++size_;
    }
    return !dropped;
  }
  /// Removes the oldest sample (precondition: not empty).
  void pop() {
    head_ = (head_ + 1) % N;
    --size_;
  }
  /// k-th oldest (0 = oldest; precondition: k < size()).
  T& at(std::size_t k) { return data_[(head_ + k) % N]; }
  const T& at(std::size_t k) const { return data_[(head_ + k) % N]; }
  T& oldest() { return at(0); }
  const T& oldest() const { return at(0); }
  T& newest() { return at(size_ - 1); }
  const T& newest() const { return at(size_ - 1); }

 private:
  std::array<T, N> data_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace fc
