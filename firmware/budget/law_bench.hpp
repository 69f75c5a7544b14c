// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "firmware/app/app_config.hpp"
#include "firmware/app/flight_status.hpp"
#include "firmware/perf/perf_counter.hpp"
#include "shared/control/attitude_controller.hpp"
#include "shared/control/l1_controller.hpp"
#include "shared/control/tecs.hpp"
#include "shared/core/vehicle_state.hpp"

namespace fw {

/// The laws whose cost is compared with PX4 v1.10's ECL on the same QEMU board.
enum class Law : std::uint8_t {
  AttitudeRate = 0,  ///< roll + pitch + yaw angle and rate control, one tick (ECL part: angle_step
                     ///< + rate_step)
  L1 = 1,            ///< one L1Controller::navigate_waypoints
  Tecs = 2,          ///< one Tecs::update
};
inline constexpr std::size_t kLawCount = 3;

struct LawReference {
  Law law;
  std::string_view name;
  std::uint32_t px4_instructions;  ///< PX4 v1.10 ECL, arm-none-eabi-g++ -O2, Cortex-M7 hard float
};
inline constexpr std::array<LawReference, kLawCount> kLawReferences{{
    {Law::AttitudeRate, "attitude_rate", 885},
    {Law::L1, "l1_navigate_waypoints", 1491},
    {Law::Tecs, "tecs_update", 752},
}};
static_assert(static_cast<std::size_t>(kLawReferences[2].law) == 2);

/// Own instances of the three laws, driven with the inputs the flight application had on each tick
/// of the trace (state, its attitude and position setpoints), each call timed on its own. The
/// counters include the cost reader's own overhead; `overhead` measures an empty scope the same way
/// so the report can subtract it.
class LawBench {
 public:
  explicit LawBench(const AppConfig& config);

  /// After FlightApp::tick. `position_tick`: position control ran this tick (50 Hz).
  void on_tick(const fc::VehicleState& state, const FlightStatus& status,
               const fc::PositionControlStatus& position, bool position_tick, float dt_s,
               CostReader read);

  const PerfCounter& perf(Law law) const { return perf_[static_cast<std::size_t>(law)]; }
  const PerfCounter& overhead() const { return overhead_; }

 private:
  AppConfig config_;
  fc::AttitudeController attitude_;
  fc::L1Controller l1_;
  fc::Tecs tecs_;
  Eigen::Vector2f leg_start_ne_ = Eigen::Vector2f::Zero();  ///< previous waypoint, m NE from home
  Eigen::Vector2f leg_end_ne_ = Eigen::Vector2f::Zero();
  std::array<PerfCounter, kLawCount> perf_{};
  PerfCounter overhead_{};
};

}  // namespace fw
