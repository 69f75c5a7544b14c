// SPDX-License-Identifier: MIT
#include "firmware/budget/law_bench.hpp"

#include "shared/control/euler.hpp"

namespace fw {
namespace {

// Keeps the compiler from hoisting work across the counter reads or dropping unused results.
inline void barrier() {
  asm volatile("" ::: "memory");
}
template <class T>
inline void keep(const T& v) {
  asm volatile("" : : "r"(&v) : "memory");
}

}  // namespace

LawBench::LawBench(const AppConfig& config)
    : config_(config),
      attitude_(config.attitude),
      l1_(config.position.l1),
      tecs_(config.position.tecs) {}

void LawBench::on_tick(const fc::VehicleState& state, const FlightStatus& status,
                       const fc::PositionControlStatus& position, bool position_tick, float dt_s,
                       CostReader read) {
  if (read == nullptr) return;
  {
    const std::uint32_t t0 = read();
    barrier();
    const std::uint32_t t1 = read();
    overhead_.add(t1 - t0);
  }

  const fc::AttitudeMeasurement m = fc::attitude_measurement(state);
  const fc::PositionControlOutput& p = status.attitude_sp;
  const fc::AttitudeSetpoint sp{p.roll_sp_rad, p.pitch_sp_rad, p.throttle_sp, p.reset_integrals,
                                true};
  {
    const std::uint32_t t0 = read();
    barrier();
    // ECL's part only (angle P, Jacobian, rate PI + FF, for roll, pitch and yaw): PX4's reference
    // number is ECL's; trims and the NaN-to-trim rule are fw_att_control's (finalize()).
    const fc::AngleLoopOutput a = attitude_.angle_step(sp, m);
    const fc::RateLoopOutput r = attitude_.rate_step(a.body_rate_sp, sp, m, a.airspeed, dt_s);
    keep(r);
    perf_[static_cast<std::size_t>(Law::AttitudeRate)].add(read() - t0);
  }
  if (!position_tick) return;

  constexpr float kPositionDtS = 0.02F;  // 50 Hz
  const Eigen::Vector2f wp(position.wp_north_m, position.wp_east_m);
  if (wp != leg_end_ne_) {  // a new leg: the previous setpoint is its start
    leg_start_ne_ = leg_end_ne_;
    leg_end_ne_ = wp;
  }
  const Eigen::Vector2f pos_ne = state.pos_ned.head<2>();
  const Eigen::Vector2f vel_ne = state.vel_ned.head<2>();
  {
    const std::uint32_t t0 = read();
    barrier();
    l1_.navigate_waypoints(leg_start_ne_, leg_end_ne_, pos_ne, vel_ne, kPositionDtS);
    keep(l1_);
    perf_[static_cast<std::size_t>(Law::L1)].add(read() - t0);
  }

  const fc::PositionControllerConfig& pc = config_.position;
  fc::TecsInput in;
  in.altitude_m = -state.pos_ned.z();
  in.climb_rate_m_s = -state.vel_ned.z();
  in.airspeed_eas_m_s = state.airspeed_ias;
  in.eas_to_tas = state.airspeed_ias > 1.0F ? state.airspeed_tas / state.airspeed_ias : 1.0F;
  in.airspeed_valid = state.airspeed_valid;
  in.accel_x_m_s2 = state.accel_b.x();
  in.r_nb = state.q_nb.toRotationMatrix();
  in.pitch_rad = m.pitch_rad;
  in.in_air = !state.landed;
  fc::TecsDemand d;
  d.altitude_sp_m = position.alt_sp_m;
  d.airspeed_sp_m_s = position.airspeed_sp_m_s;
  d.airspeed_min_m_s = pc.airspeed_min_m_s;
  d.airspeed_max_m_s = pc.airspeed_max_m_s;
  d.pitch_min_rad = pc.pitch_min_rad;
  d.pitch_max_rad = pc.pitch_max_rad;
  d.throttle_min = pc.throttle_min;
  d.throttle_max = pc.throttle_max;
  d.throttle_cruise = pc.throttle_cruise;
  d.climbout = position.climbout;
  d.pitch_min_climbout_rad = pc.takeoff_pitch_min_rad;
  {
    const std::uint32_t t0 = read();
    barrier();
    const fc::TecsOutput out = tecs_.update(in, d, kPositionDtS);
    keep(out);
    perf_[static_cast<std::size_t>(Law::Tecs)].add(read() - t0);
  }
}

}  // namespace fw
