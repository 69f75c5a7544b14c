// SPDX-License-Identifier: MIT
#include "sim/sitl/basic_autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sim::sitl {
namespace {

constexpr float kG = 9.80665F;
constexpr float kPi = std::numbers::pi_v<float>;

float cross2(float ax, float ay, float bx, float by) {
  return ax * by - ay * bx;
}

}  // namespace

BasicAutopilot::BasicAutopilot(std::span<const fc::MissionItem> mission, const Config& config)
    : mission_(mission.begin(), mission.end()), cfg_(config) {}

float BasicAutopilot::RatePi::update(float err, float sp, float p, float i, float ff, float scaler,
                                     float dt, bool integrate) {
  if (integrate) integ = std::clamp(integ + err * i * dt * scaler * scaler, -0.4F, 0.4F);
  return sp * ff * scaler + err * p * scaler * scaler + integ;
}

float BasicAutopilot::l1_roll(const fc::VehicleState& s, float& target_alt) {
  const float pn = s.pos_ned.x();
  const float pe = s.pos_ned.y();
  const float vn = s.vel_ned.x();
  const float ve = s.vel_ned.y();
  const float vg = std::max(std::hypot(vn, ve), 3.0F);
  const float l1_ratio = cfg_.l1_damping * cfg_.l1_period_s / kPi;
  const float l1 = l1_ratio * vg;
  const float k_l1 = 4.0F * cfg_.l1_damping * cfg_.l1_damping;

  if (status_.mission_finished || mission_.empty()) return 0.0F;
  const fc::MissionItem& wp = mission_[status_.mission_index];
  target_alt = wp.alt_m;
  if (wp.command == fc::MissionCommand::Takeoff) {
    if (-s.pos_ned.z() > wp.alt_m - 5.0F) {
      prev_north_ = pn;
      prev_east_ = pe;
      ++status_.mission_index;
      if (status_.mission_index >= mission_.size()) status_.mission_finished = true;
    }
    return 0.0F;  // climb on the launch heading
  }

  const float dn = wp.north_m - pn;
  const float de = wp.east_m - pe;
  const float dist = std::hypot(dn, de);
  if (dist < std::max(cfg_.acceptance_radius_m,
                      wp.acceptance_radius_m > 0 ? wp.acceptance_radius_m : l1)) {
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

  // L1 (PX4 ecl_l1): track the line from the previous waypoint A to this one B.
  float abn = wp.north_m - prev_north_;
  float abe = wp.east_m - prev_east_;
  const float ab_len = std::hypot(abn, abe);
  float eta = 0.0F;
  if (ab_len < 1.0F) {
    eta = std::atan2(cross2(vn, ve, dn, de), vn * dn + ve * de);
  } else {
    abn /= ab_len;
    abe /= ab_len;
    const float apn = pn - prev_north_;
    const float ape = pe - prev_east_;
    const float ap_len = std::hypot(apn, ape);
    if (ap_len > l1 && (apn * abn + ape * abe) / ap_len < -0.7071F) {
      eta = std::atan2(cross2(vn, ve, -apn, -ape), -(vn * apn + ve * ape));  // back to A first
    } else {
      const float xtrack = cross2(abn, abe, apn, ape);  // + right of the track
      const float eta1 = std::asin(std::clamp(-xtrack / l1, -0.7071F, 0.7071F));
      const float eta2 = std::atan2(cross2(vn, ve, abn, abe), vn * abn + ve * abe);
      eta = eta1 + eta2;
    }
  }
  eta = std::clamp(eta, -kPi / 2.0F, kPi / 2.0F);
  const float a_lat = k_l1 * vg * vg / l1 * std::sin(eta);
  return std::atan(a_lat / kG);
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
    roll_sp = l1_roll(s, target_alt);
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
  const bool integrate = alt > 2.0F;
  out[fc::Actuator::AilL] =
      roll_pi_.update(p_sp - s.rates_b.x(), p_sp, 0.05F, 0.1F, 0.5F, scaler, dt, integrate);
  out[fc::Actuator::AilR] = out[fc::Actuator::AilL];
  out[fc::Actuator::Ele] =
      pitch_pi_.update(q_sp - s.rates_b.y(), q_sp, 0.08F, 0.1F, 0.5F, scaler, dt, integrate);
  out[fc::Actuator::Rud] =
      yaw_pi_.update(r_sp - s.rates_b.z(), r_sp, 0.05F, 0.0F, 0.3F, scaler, dt, integrate);
  out[fc::Actuator::Thr] = std::clamp(thr, 0.0F, 1.0F);
  for (fc::Actuator a :
       {fc::Actuator::AilL, fc::Actuator::AilR, fc::Actuator::Ele, fc::Actuator::Rud}) {
    out[a] = std::clamp(out[a], -1.0F, 1.0F);
  }
  return out;
}

}  // namespace sim::sitl
