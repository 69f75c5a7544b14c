// SPDX-License-Identifier: MIT
#include "firmware/budget/failure_bench.hpp"

#include "hal/cortex_m7/cortex_m7.hpp"

namespace fw {
namespace {

// Keeps the compiler from moving work across the counter reads or dropping unused results.
inline void barrier() {
  asm volatile("" ::: "memory");
}

std::uint32_t per_call(std::uint32_t batch) {
  return (batch + FailureBench::kCopies - 1U) / FailureBench::kCopies;
}

}  // namespace

FailureBench::FailureBench(const fc::FailureConfig& config) {
  for (fc::FailureSystem& f : copies_) (void)f.configure(config);
}

void FailureBench::on_tick(std::uint64_t now_us, std::span<const std::uint16_t> rc_pulse_us,
                           const FlightStatus& status, bool attitude_ran, CostReader read) {
  if (read == nullptr) return;
  // Interrupts are masked over each reading: a SysTick handler (every 10^6 instructions) that
  // lands in a batch is not the failure code's cost. A pending tick runs when they are unmasked.
  const std::uint32_t primask = hal::cm7::save_and_disable_irq();
  {
    const std::uint32_t t0 = read();
    barrier();
    for (fc::FailureSystem& f : copies_) f.decide(now_us, rc_pulse_us);
    barrier();
    const std::uint32_t c = per_call(read() - t0);
    if (c > decide_.max() || decide_.count() == 0U) worst_decide_us_ = now_us;
    decide_.add(c);
  }
  if (attitude_ran) {
    for (fc::FailureSystem& f : copies_) (void)f.inject_channels(status.demand);
  }
  std::array<fc::ActuatorCommands, kCopies> out{};
  {
    const std::uint32_t t0 = read();
    barrier();
    for (std::uint32_t i = 0; i < kCopies; ++i) out[i] = copies_[i].inject(status.commanded);
    barrier();
    const std::uint32_t c = per_call(read() - t0);
    if (c > inject_.max() || inject_.count() == 0U) worst_inject_us_ = now_us;
    inject_.add(c);
  }
  hal::cm7::restore_irq(primask);
  for (std::uint32_t i = 0; i < kCopies; ++i) {
    if (copies_[i].mask() != status.failure_mask || out[i].value != status.output.value) {
      ++mismatches_;
      break;
    }
  }
}

}  // namespace fw
