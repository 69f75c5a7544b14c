// SPDX-License-Identifier: MIT
#include "firmware/budget/failure_bench.hpp"

#include <algorithm>
#include <bit>

#include "firmware/app/sensor_failure_input.hpp"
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

FailureBench::FailureBench(const fc::FailureConfig& config) : config_(config) {
  for (fc::FailureSystem& f : std::get_if<FailureBenchCopies>(&rig_)->systems)
    (void)f.configure(config);
}

bool FailureBench::run_joint(const fc::SensorFailureConfig& sensors, const SensorInput& sample,
                             std::uint64_t start_us, std::uint32_t ticks) {
  FailureBenchJoint& j = rig_.emplace<FailureBenchJoint>();
  (void)j.system.configure(config_);
  fc::SensorFailureConfig joint = sensors;
  joint.joint = true;
  const fc::FailureTableCheck c = j.system.configure_sensors(joint, j.storage);
  if ((!c.ok() && c.error != fc::FailureTableError::Unreachable) || !j.system.joint()) return false;
  // The RC frame of a switch held on (the configured channel above its threshold).
  std::array<std::uint16_t, 16> rc{};
  rc.fill(1500);
  if (config_.rc_channel >= 1U && config_.rc_channel <= rc.size()) {
    rc[config_.rc_channel - 1U] = static_cast<std::uint16_t>(config_.rc_threshold_us + 100U);
  }
  const std::span<const std::uint16_t> channels(rc);
  const fc::ActuatorCommands commanded{};
  const std::uint32_t primask = hal::cm7::save_and_disable_irq();
  fine_.calibrate(64);
  std::uint8_t sensors_before = 0;
  for (std::uint32_t k = 0; k < ticks; ++k) {
    const std::uint64_t now_us = start_us + std::uint64_t{k} * 4000U;
    joint_decide_.add(fine_.cost([&] { j.system.decide(now_us, channels); }));
    // The drivers' new buffer of this tick (not timed), attacked in place as FlightApp::tick
    // does: with no sensor failed, nothing.
    j.samples = sample;
    sensor_inject_.add(fine_.cost([&] {
      if (j.system.sensor_injector().mask() != 0U) {
        inject_sensor_failures(j.system.sensor_injector(), j.samples);
      }
    }));
    (void)j.system.inject(commanded);
    const std::uint8_t now_failed = j.system.sensor_injector().mask();
    joint_sensor_onsets_ += static_cast<std::uint32_t>(
        std::popcount(static_cast<unsigned>(now_failed & ~sensors_before)));
    joint_max_sensors_ = std::max<std::uint32_t>(
        joint_max_sensors_, static_cast<std::uint32_t>(std::popcount(now_failed)));
    sensors_before = now_failed;
    // The SysTick that fell due runs between ticks, not inside a reading.
    hal::cm7::restore_irq(primask);
    (void)hal::cm7::save_and_disable_irq();
  }
  hal::cm7::restore_irq(primask);
  return true;
}

void FailureBench::on_tick(std::uint64_t now_us, std::span<const std::uint16_t> rc_pulse_us,
                           const FlightStatus& status, bool attitude_ran, CostReader read) {
  FailureBenchCopies* copies = std::get_if<FailureBenchCopies>(&rig_);
  if (read == nullptr || copies == nullptr) return;
  // Interrupts are masked over each reading: a SysTick handler (every 10^6 instructions) that
  // lands in a batch is not the failure code's cost. A pending tick runs when they are unmasked.
  const std::uint32_t primask = hal::cm7::save_and_disable_irq();
  {
    const std::uint32_t t0 = read();
    barrier();
    for (fc::FailureSystem& f : copies->systems) f.decide(now_us, rc_pulse_us);
    barrier();
    const std::uint32_t c = per_call(read() - t0);
    if (c > decide_.max() || decide_.count() == 0U) worst_decide_us_ = now_us;
    decide_.add(c);
  }
  if (attitude_ran) {
    for (fc::FailureSystem& f : copies->systems) (void)f.inject_channels(status.demand);
  }
  std::array<fc::ActuatorCommands, kCopies> out{};
  {
    const std::uint32_t t0 = read();
    barrier();
    for (std::uint32_t i = 0; i < kCopies; ++i)
      out[i] = copies->systems[i].inject(status.commanded);
    barrier();
    const std::uint32_t c = per_call(read() - t0);
    if (c > inject_.max() || inject_.count() == 0U) worst_inject_us_ = now_us;
    inject_.add(c);
  }
  hal::cm7::restore_irq(primask);
  for (std::uint32_t i = 0; i < kCopies; ++i) {
    if (copies->systems[i].mask() != status.failure_mask || out[i].value != status.output.value) {
      ++mismatches_;
      break;
    }
  }
}

}  // namespace fw
