// SPDX-License-Identifier: MIT
#pragma once
// A small reference autopilot for the simulator's own physics tests (a bank held exactly, an
// altitude held without TECS): launch detection, climb-out, waypoint sequencing, altitude and
// airspeed hold of its own, and the flight code's laws where they exist (shared/control: PX4's L1
// guidance and the body-rate PI+FF controllers), with coordinated-turn rates and a direct mixer in
// the project's actuator sign convention.
#include <optional>
#include <span>
#include <vector>

#include "shared/control/l1_controller.hpp"
#include "shared/control/rate_pi_controller.hpp"
#include "shared/core/mission_item.hpp"
#include "sim/sitl/autopilot.hpp"

namespace sim::sitl {

class BasicAutopilot final : public Autopilot {
 public:
  struct Config {
    float cruise_speed_m_s = 15.0F;
    float trim_throttle = 0.3F;
    float l1_period_s = 15.0F;
    float l1_damping = 0.75F;
    float roll_limit_rad = 0.61F;  ///< 35 deg
    float acceptance_radius_m = 20.0F;
    float climbout_pitch_rad = 0.2F;
    float launch_accel_m_s2 = 30.0F;    ///< PX4 LAUN_CAT_A
    float launch_accel_time_s = 0.05F;  ///< PX4 LAUN_CAT_T
    bool loop_mission = false;          ///< after the last item, start again at the first
  };

  BasicAutopilot(std::span<const fc::MissionItem> mission, const Config& config);
  explicit BasicAutopilot(std::span<const fc::MissionItem> mission)
      : BasicAutopilot(mission, Config{}) {}

  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& state,
                            const hal::RcFrame& rc) override;
  AutopilotStatus status() const override { return status_; }

  /// Test hooks: hold this bank angle (rad, + right) instead of the L1 demand; hold this altitude.
  void set_bank_override(std::optional<float> roll_rad) { bank_override_ = roll_rad; }
  void set_altitude_override(std::optional<float> alt_m) { alt_override_ = alt_m; }
  /// Skip launch detection (the scenario starts in the air).
  void start_airborne() { phase_ = Phase::Mission; }

 private:
  enum class Phase { Ground, Climbout, Mission };

  float l1_roll(const fc::VehicleState& s, float dt, float& target_alt);

  std::vector<fc::MissionItem> mission_;
  Config cfg_;
  AutopilotStatus status_;
  Phase phase_ = Phase::Ground;
  std::optional<float> bank_override_;
  std::optional<float> alt_override_;
  float launch_timer_s_ = 0.0F;
  float speed_integ_ = 0.0F;
  float alt_integ_ = 0.0F;
  fc::L1Controller l1_;
  fc::RatePiController roll_pi_, pitch_pi_, yaw_pi_;
  std::uint64_t last_us_ = 0;
  bool have_last_ = false;
  float prev_north_ = 0.0F, prev_east_ = 0.0F;  ///< start of the current leg
};

}  // namespace sim::sitl
