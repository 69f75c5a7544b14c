// SPDX-License-Identifier: MIT
// Estimator cost image (QEMU mps2-an500, Cortex-M7): drives fc::Ekf with a deterministic sensor
// stream produced in the image (the estimator tests' kinematic flight: 20 s straight, then a
// 0.15 rad/s turn, wind (3, -2) m/s, the simulator's sensor rates and GPS latency) and counts
// the instructions of every tick (the samples pushed that tick and Ekf::update; the synthetic
// truth is made before the count) under -icount shift=0. Prints the whole tick's mean and worst,
// the prediction ticks (the filter's 8 ms step), the fusion ticks by group and those with
// nothing due (the output predictor alone), beside PX4 v1.10's EKF on the same QEMU board.
// Exit 0: the gates hold (worst tick <= 15,000, mean <= 12,000 instructions); 1: a gate missed.
// `-append "mode=report"` (the firmware test) prints the same and exits 0 unless the filter
// failed (not aligned, reset, or a fusion group never ran).
#include <algorithm>
#include <array>
#include <cstdint>

#include "firmware/boards/common/app_main.hpp"
#include "firmware/boards/qemu-m7/mps2_board.hpp"
#include "firmware/text/text_buffer.hpp"
#include "hal/mps2/an500_memory_map.hpp"
#include "shared/estimation/ekf.hpp"
#include "shared/estimation/testing/synthetic_flight.hpp"

namespace {

constexpr std::uint32_t kTickGateWorst = 15'000;  ///< the whole 250 Hz tick's estimator share
constexpr std::uint32_t kTickGateMean = 12'000;
constexpr float kFlightS = 40.0F;  ///< 20 s straight, 20 s turning
constexpr float kSkipS = 1.0F;     ///< alignment and the horizon's filling are not counted

struct Stat {
  std::uint64_t sum = 0;
  std::uint32_t count = 0, max = 0;
  void add(std::uint32_t v) {
    sum += v;
    ++count;
    max = std::max(max, v);
  }
  std::uint32_t mean() const { return count == 0 ? 0 : static_cast<std::uint32_t>(sum / count); }
};

std::uint32_t read_instructions() {
  return fw::Mps2An500Board::kCostCounter.count();
}

// Static: the filter (its covariance and buffers) stays off the 16 KiB stack.
fc::Ekf g_ekf{[] {
  fc::EkfConfig c;
  c.gps_delay_us = 100'000;
  c.airspeed_delay_us = 0;
  c.mag_declination_rad = 0.0475F;  // atan2(0.01, 0.21): the flight's earth field
  return c;
}()};

}  // namespace

int fw::app_main() {
  static Mps2An500Board board;
  auto& console = board.console();
  fc::testing::SyntheticFlight f;
  f.turn_start_s = 20.0F;
  f.yaw_rate_rad_s = 0.15F;
  f.wind_ne_m_s = {3.0F, -2.0F};

  // Index 0: a fusion tick with nothing due (the output predictor alone); then the fusion groups
  // (GPS velocity, GPS position, magnetometer x-y, magnetometer z and declination, air data), then
  // the prediction ticks (the filter's 8 ms step; a prediction tick never fuses).
  constexpr std::size_t kPredict = 6;
  std::array<Stat, 7> by_group{};
  Stat tick;
  const auto ticks = static_cast<std::uint32_t>(kFlightS * 1e6F / static_cast<float>(f.tick_us));
  for (std::uint32_t k = 0; k < ticks; ++k) {
    const std::uint64_t delayed0 = g_ekf.time_delayed_us();
    // The synthetic truth is made outside the count: the tick's cost is the estimator's (the
    // samples pushed, then Ekf::update).
    const fc::testing::SyntheticFlight::TickSamples samples = f.samples();
    const std::uint32_t t0 = read_instructions();
    samples.apply(g_ekf);
    const std::uint32_t cost = read_instructions() - t0;
    f.now_us += f.tick_us;
    if (f.time_s() < kSkipS) continue;
    tick.add(cost);
    const bool predicted = g_ekf.time_delayed_us() != delayed0;
    by_group[predicted ? kPredict : static_cast<std::size_t>(g_ekf.status().last_tick_fusion)].add(
        cost);
  }
  const char* names[] = {"output_only", "gps_vel",          "gps_pos", "mag_xy",
                         "mag_z_decl",  "baro_airspd_beta", "predict"};
  // PX4 v1.10's EKF (ECL) on this board with the same flags, steady fixed-wing flight: its
  // covariance prediction, a GPS fusion (velocity and position), a 3-axis magnetometer fusion.
  const std::uint32_t px4_mean[] = {0, 55'566, 55'566, 68'016, 68'016, 0, 11'142};
  TextBuffer<200> line;
  for (std::size_t g = 0; g < by_group.size(); ++g) {
    line.clear();
    line << "ekf group=" << names[g] << " count=";
    line.dec(by_group[g].count) << " mean=";
    line.dec(by_group[g].mean()) << " max=";
    line.dec(by_group[g].max) << " px4=";
    if (px4_mean[g] == 0) {
      line << "n/a";
    } else {
      line.dec(px4_mean[g]);
    }
    line << "\n";
    console.write(line.view());
  }
  line.clear();
  line << "ekf tick count=";
  line.dec(tick.count) << " mean=";
  line.dec(tick.mean()) << " max=";
  line.dec(tick.max) << " gate_mean=";
  line.dec(kTickGateMean) << " gate_max=";
  line.dec(kTickGateWorst) << " px4_mean=25868 px4_max=163600 resolution=";
  line.dec(hal::mps2::an500::kNsPerTick)
      << " valid=" << (g_ekf.output().valid ? "1" : "0") << " resets=";
  line.dec(g_ekf.status().filter_reset_count) << "\n";
  console.write(line.view());
  bool works = g_ekf.output().valid && g_ekf.status().filter_reset_count == 0;
  for (const Stat& s : by_group) works = works && s.count > 0;
  const bool gates = tick.max <= kTickGateWorst && tick.mean() <= kTickGateMean;
  console.write(!works  ? "ekf: FILTER FAILED\n"
                : gates ? "ekf: gates met\n"
                        : "ekf: OVER (worst or mean above its gate)\n");
  if (!works) return 1;
  if (board.option("mode") == "report") return 0;
  return gates ? 0 : 1;
}
