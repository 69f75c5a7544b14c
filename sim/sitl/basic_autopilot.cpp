// SPDX-License-Identifier: MIT
#include "sim/sitl/basic_autopilot.hpp"

#include <algorithm>
#include <cmath>

namespace sim::sitl {
namespace {

constexpr float kG = 9.80665F;

}  // namespace

BasicAutopilot::BasicAutopilot(std::span<const fc::MissionItem> mission, const Config& config)
    : mission_(mission.begin(), mission.end()), cfg_(config) {
  fc::L1Config l1;
  l1.period_s = cfg_.l1_period_s;
  l1.damping = cfg_.l1_damping;
  l1.roll_limit_rad = cfg_.roll_limit_rad;
  l1_.configure(l1);
  // Rate PI+FF gains (per rad/s, normalised output), integrators bounded at 0.4.
  roll_pi_.set_gains({.p = 0.05F, .i = 0.1F, .ff = 0.5F, .imax = 0.4F});
  pitch_pi_.set_gains({.p = 0.08F, .i = 0.1F, .ff = 0.5F, .imax = 0.4F});
  yaw_pi_.set_gains({.p = 0.05F, .i = 0.0F, .ff = 0.3F, .imax = 0.4F});
}

float BasicAutopilot::l1_roll(const fc::VehicleState& s, float dt, float& target_alt) {
  const Eigen::Vector2f pos(s.pos_ned.x(), s.pos_ned.y());
  const Eigen::Vector2f vel(s.vel_ned.x(), s.vel_ned.y());

  if (status_.mission_finished || mission_.empty()) return 0.0F;
  const fc::MissionItem& wp = mission_[status_.mission_index];
  target_alt = wp.alt_m;
  if (wp.command == fc::MissionCommand::Takeoff) {
    if (-s.pos_ned.z() > wp.alt_m - 5.0F) {
      prev_north_ = pos.x();
      prev_east_ = pos.y();
      ++status_.mission_index;
      if (status_.mission_index >= mission_.size()) status_.mission_finished = true;
    }
    return 0.0F;  // climb on the launch heading
  }

  const Eigen::Vector2f b(wp.north_m, wp.east_m);
  const float radius = wp.acceptance_radius_m > 0 ? wp.acceptance_radius_m : l1_.l1_distance();
  if ((b - pos).norm() < std::max(cfg_.acceptance_radius_m, radius)) {
    prev_north_ = wp.north_m;
    prev_east_ = wp.east_m;
    ++status_.mission_index;
    if (status_.mission_index >= mission_.size()) {
      if (cfg_.loop_mission) {
        status_.mission_index = 0;
        while (status_.mission_index < mission_.size() &&
               mission_[status_.mission_index].command == fc::MissionCommand::Takeoff) {
          ++status_.mission_index;
        }
        if (status_.mission_index >= mission_.size()) status_.mission_finished = true;
      } else {
        status_.mission_finished = true;
      }
    }
    return 0.0F;
  }
  // PX4's L1 on the line from the previous waypoint to this one.
  l1_.navigate_waypoints(Eigen::Vector2f(prev_north_, prev_east_), b, pos, vel, dt);
  return l1_.roll_setpoint();
}

fc::ActuatorCommands BasicAutopilot::tick(std::uint64_t now_us, const fc::VehicleState& s,
                                          const hal::RcFrame&) {
  const float dt =
      have_last_ ? std::clamp(static_cast<float>(now_us - last_us_) * 1e-6F, 1e-4F, 0.05F) : 0.004F;
  last_us_ = now_us;
  have_last_ = true;

  const Eigen::Matrix3f r = s.q_nb.toRotationMatrix();
  const float roll = std::atan2(r(2, 1), r(2, 2));
  const float pitch = std::asin(std::clamp(-r(2, 0), -1.0F, 1.0F));
  const float alt = -s.pos_ned.z();
  const float climb = -s.vel_ned.z();
  const float v = std::max(s.airspeed_tas, 3.0F);

  fc::ActuatorCommands out{};
  if (phase_ == Phase::Ground) {
    launch_timer_s_ = s.accel_b.x() > cfg_.launch_accel_m_s2 ? launch_timer_s_ + dt : 0.0F;
    if (launch_timer_s_ >= cfg_.launch_accel_time_s) {
      phase_ = Phase::Climbout;
      prev_north_ = s.pos_ned.x();
      prev_east_ = s.pos_ned.y();
    }
    return out;  // motor off and surfaces neutral until launched
  }

  float roll_sp = 0.0F;
  float pitch_sp = 0.0F;
  float thr = 0.0F;
  float target_alt = alt;
  const bool climbout = phase_ == Phase::Climbout;
  if (climbout) {
    pitch_sp = cfg_.climbout_pitch_rad;
    thr = 1.0F;
    if (alt > 10.0F) phase_ = Phase::Mission;
  } else {
    roll_sp = l1_roll(s, dt, target_alt);
    if (alt_override_) target_alt = *alt_override_;
    if (bank_override_) roll_sp = *bank_override_;
    // Altitude: climb-rate demand, then pitch from the climb-rate error (plus its integral).
    const float climb_sp = std::clamp(0.25F * (target_alt - alt), -3.0F, 3.0F);
    const float climb_err = climb_sp - climb;
    alt_integ_ = std::clamp(alt_integ_ + 0.05F * climb_err * dt, -0.15F, 0.15F);
    pitch_sp = std::clamp(0.03F + climb_sp / v + 0.08F * climb_err + alt_integ_, -0.35F, 0.35F);
    // Airspeed with throttle; more throttle to climb and to hold the load factor in a bank.
    const float v_err = cfg_.cruise_speed_m_s - s.airspeed_tas;
    speed_integ_ = std::clamp(speed_integ_ + 0.03F * v_err * dt, -0.3F, 0.5F);
    const float bank = std::clamp(std::abs(roll), 0.0F, 1.0F);
    thr = cfg_.trim_throttle + 0.1F * v_err + speed_integ_ + 0.05F * climb_sp +
          0.5F * (1.0F / std::cos(bank) - 1.0F);
  }
  roll_sp = std::clamp(roll_sp, -cfg_.roll_limit_rad, cfg_.roll_limit_rad);

  // Angle loops (PX4 FW_R_TC / FW_P_TC) and the coordinated-turn body rates.
  const float roll_dot = std::clamp((roll_sp - roll) / 0.4F, -1.5F, 1.5F);
  const float pitch_dot = std::clamp((pitch_sp - pitch) / 0.4F, -1.0F, 1.0F);
  const float yaw_dot = kG * std::tan(std::clamp(roll, -1.0F, 1.0F)) / v;
  const float p_sp = roll_dot - std::sin(pitch) * yaw_dot;
  const float q_sp = std::cos(roll) * pitch_dot + std::cos(pitch) * std::sin(roll) * yaw_dot;
  const float r_sp = -std::sin(roll) * pitch_dot + std::cos(roll) * std::cos(pitch) * yaw_dot;

  const float scaler = std::clamp(cfg_.cruise_speed_m_s / v, 0.5F, 2.0F);
  const bool lock_integrators = alt <= 2.0F;
  out[fc::Actuator::AilL] = roll_pi_.update(p_sp, s.rates_b.x(), scaler, dt, lock_integrators);
  out[fc::Actuator::AilR] = out[fc::Actuator::AilL];
  out[fc::Actuator::Ele] = pitch_pi_.update(q_sp, s.rates_b.y(), scaler, dt, lock_integrators);
  out[fc::Actuator::Rud] = yaw_pi_.update(r_sp, s.rates_b.z(), scaler, dt, lock_integrators);
  out[fc::Actuator::Thr] = std::clamp(thr, 0.0F, 1.0F);
  for (fc::Actuator a :
       {fc::Actuator::AilL, fc::Actuator::AilR, fc::Actuator::Ele, fc::Actuator::Rud}) {
    out[a] = std::clamp(out[a], -1.0F, 1.0F);
  }
  return out;
}

}  // namespace sim::sitl
