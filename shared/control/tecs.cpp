// SPDX-License-Identifier: MIT
#include "shared/control/tecs.hpp"

#include <algorithm>
#include <cmath>

#include "shared/core/fast_min_max.hpp"

namespace fc {
namespace {

constexpr float kGravity = 9.80665F;        ///< m/s^2
constexpr float kTasStateMin = 3.0F;        ///< m/s, keeps the 1/V gains bounded
constexpr float kTasWindupGuard = 3.1F;     ///< m/s: below it the TAS-rate integrator only rises
constexpr float kSpeedDerivAlpha = 0.05F;   ///< weight of the new sample in the dV/dt low-pass
constexpr float kHgtFirstCall = 0.1F;       ///< m: |previous demand| below it means "first call"
constexpr float kSqrt2 = 1.4142136F;        ///< 2 zeta omega with zeta = 1/sqrt(2)
constexpr float kDescentSteError = 200.0F;  ///< J/kg: "very low energy" for uncommanded descent

}  // namespace

Tecs::Tecs(const TecsConfig& config) {
  configure(config);
}

void Tecs::configure(const TecsConfig& config) {
  config_ = config;
  // What follows from the parameters alone, once here instead of on every update (the same
  // expressions, so the same bits).
  ste_rate_max_ = config_.climb_rate_max_m_s * kGravity;
  ste_rate_min_ = -config_.sink_rate_min_m_s * kGravity;
  ste_to_throttle_ = 1.0F / (config_.throttle_time_const_s * (ste_rate_max_ - ste_rate_min_));
  speed_weight_ = std::clamp(config_.speed_weight, 0.0F, 2.0F);
  throttle_slew_ = std::fabs(config_.throttle_slew_per_s) > 0.01F;
}

void Tecs::reset() {
  initialised_ = false;
}

TecsOutput Tecs::update(const TecsInput& in, const TecsDemand& d, float dt_s) {
  // PX4 clamps dt to [DT_MIN, DT_MAX] and carries on: a gap is flown as one 1 s step, the
  // states are not re-initialised. NaN is counted and flown as the longest step.
  const bool dt_long = !(dt_s <= kDtMax);
  if (dt_long || dt_s < kDtMin) ++st_.dt_clamped_count;
  dt_ = dt_long ? kDtMax : fast_max(dt_s, kDtMin);
  st_.dt_s = dt_;

  airspeed_enabled_ = in.airspeed_valid && std::isfinite(in.airspeed_eas_m_s);
  // PX4: without airspeed the estimate is fixed halfway between the limits.
  const float eas =
      airspeed_enabled_ ? in.airspeed_eas_m_s : 0.5F * (d.airspeed_min_m_s + d.airspeed_max_m_s);
  eas2tas_ = std::isfinite(in.eas_to_tas) && in.eas_to_tas > 0.0F ? in.eas_to_tas : 1.0F;

  throttle_max_ = d.throttle_max;
  throttle_min_ = d.throttle_min;
  pitch_max_ = d.pitch_max_rad;
  pitch_min_ = d.pitch_min_rad;
  st_.climbout = d.climbout;

  if (!in.in_air) initialised_ = false;
  vert_pos_ = in.altitude_m;
  vert_vel_ = in.climb_rate_m_s;
  // dV/dt along the flight path from the accelerometer (a_x minus gravity's share along x),
  // low-passed as PX4 does (0.95 old + 0.05 new); 0 while airspeed is not used.
  if (airspeed_enabled_) {
    const float raw = in.r_nb(2, 0) * kGravity + in.accel_x_m_s2;
    st_.speed_derivative_m_s2 =
        (1.0F - kSpeedDerivAlpha) * st_.speed_derivative_m_s2 + kSpeedDerivAlpha * raw;
  } else {
    st_.speed_derivative_m_s2 = 0.0F;
  }
  initialise_states(in, d, eas * eas2tas_);
  if (!in.in_air) {
    // Not flying: PX4 runs nothing; the demands rest at the (re)initialised pitch and no throttle.
    out_.pitch_sp_rad = last_pitch_;
    out_.throttle_sp = 0.0F;
    return out_;
  }

  update_speed(d, eas);

  // Underspeed: slow and already at (nearly) full throttle; stays latched while below the demand.
  // Throttle is the previous output (PX4's _throttle_setpoint): 0 on the first step in the air.
  st_.underspeed =
      (st_.tas_state_m_s < tas_min_ * 0.9F && out_.throttle_sp >= throttle_max_ * 0.95F) ||
      (vert_pos_ < st_.hgt_sp_adj_m && st_.underspeed);

  // Weights of the energy balance: w = 0 height only, w = 2 speed only (PX4's SEB law).
  float w = speed_weight_;
  if (!airspeed_enabled_) {
    w = 0.0F;
  } else if (st_.underspeed || d.climbout) {
    w = 2.0F;
  }
  st_.ske_weight = w;
  st_.spe_weight = 2.0F - w;

  // Uncommanded descent: energy far below the demand and falling while the throttle is high.
  const float ste_rate = spe_rate_ + ske_rate_;
  const bool enter = !st_.uncommanded_descent && !st_.underspeed &&
                     st_.ste_error > kDescentSteError && ste_rate < 0.0F &&
                     out_.throttle_sp >= throttle_max_ * 0.9F;
  const bool leave = st_.uncommanded_descent && (st_.underspeed || st_.ste_error < 0.0F);
  if (enter) {
    st_.uncommanded_descent = true;
  } else if (leave) {
    st_.uncommanded_descent = false;
  }

  // Speed demand: minimum speed while recovering, else the setpoint, rate-limited by half the
  // energy-rate authority so TECS keeps margin for height.
  float tas_sp = tas_sp_;
  if (st_.uncommanded_descent || st_.underspeed) tas_sp = tas_min_;
  st_.tas_sp_adj_m_s = fast_clamp(tas_sp, tas_min_, tas_max_);
  const float v = st_.tas_state_m_s;
  st_.tas_rate_sp_m_s2 = fast_clamp((st_.tas_sp_adj_m_s - v) * config_.speed_rate_p,
                                    0.5F * ste_rate_min_ / v, 0.5F * ste_rate_max_ / v);

  update_height(d.altitude_sp_m);

  spe_sp_ = st_.hgt_sp_adj_m * kGravity;
  ske_sp_ = 0.5F * st_.tas_sp_adj_m_s * st_.tas_sp_adj_m_s;
  spe_rate_sp_ = st_.hgt_rate_sp_m_s * kGravity;
  ske_rate_sp_ = v * st_.tas_rate_sp_m_s2;
  spe_ = vert_pos_ * kGravity;
  ske_ = 0.5F * v * v;
  spe_rate_ = vert_vel_ * kGravity;
  ske_rate_ = v * st_.speed_derivative_m_s2;

  update_throttle(in, d.throttle_cruise);
  update_pitch();
  return out_;
}

void Tecs::initialise_states(const TecsInput& in, const TecsDemand& d, float tas) {
  if (!initialised_) {
    // First run or on the ground: start the filters from the measurements. PX4 zeroes the
    // vertical velocity state here, so this step's climb-rate energy term is 0.
    vert_vel_ = 0.0F;
    st_.tas_rate_state = 0.0F;
    st_.tas_state_m_s = tas;  // the filter step clamps it to kTasStateMin
    st_.throttle_integ = 0.0F;
    st_.pitch_integ = 0.0F;
    last_throttle_ = in.in_air ? d.throttle_cruise : 0.0F;
    last_pitch_ = fast_clamp(in.pitch_rad, pitch_min_, pitch_max_);
    st_.pitch_sp_unclamped_rad = last_pitch_;
    hgt_sp_adj_prev_ = in.altitude_m;
    st_.hgt_sp_adj_m = in.altitude_m;
    hgt_sp_prev_ = in.altitude_m;
    hgt_sp_in_prev_ = in.altitude_m;
    st_.hgt_sp_m = in.altitude_m;
    st_.tas_sp_adj_m_s = tas;
    st_.underspeed = false;
    st_.uncommanded_descent = false;
    st_.ste_rate_error = 0.0F;
    st_.ste_error = 0.0F;
    out_.pitch_sp_rad = last_pitch_;
    initialised_ = in.in_air;
  } else if (d.climbout) {
    // Climbout: pitch at least the climbout minimum, throttle pinned at max, and the height and
    // speed demands track the aircraft so no error builds up before the climbout ends.
    pitch_min_ = d.pitch_min_climbout_rad;
    throttle_min_ = throttle_max_ - 0.01F;
    hgt_sp_adj_prev_ = in.altitude_m;
    st_.hgt_sp_adj_m = in.altitude_m;
    hgt_sp_prev_ = in.altitude_m;
    st_.tas_sp_adj_m_s = tas;
    st_.underspeed = false;
    st_.uncommanded_descent = false;
  }
}

void Tecs::update_speed(const TecsDemand& d, float eas) {
  const float eas2tas = eas2tas_;
  tas_sp_ = d.airspeed_sp_m_s * eas2tas;
  tas_max_ = d.airspeed_max_m_s * eas2tas;
  tas_min_ = d.airspeed_min_m_s * eas2tas;

  // 2nd-order complementary filter: low frequencies from the airspeed sensor, high frequencies
  // from the integrated along-track acceleration. Natural frequency FW_T_SPD_OMEGA, zeta 0.707.
  const float omega = config_.speed_omega_rad_s;
  const float err = eas * eas2tas - st_.tas_state_m_s;
  float rate_state_in = err * omega * omega;
  // Anti-windup: near the 3 m/s floor the integrator may only rise.
  if (st_.tas_state_m_s < kTasWindupGuard) rate_state_in = fast_max(rate_state_in, 0.0F);
  st_.tas_rate_state += rate_state_in * dt_;
  const float tas_rate_in = err * omega * kSqrt2 + st_.tas_rate_state + st_.speed_derivative_m_s2;
  st_.tas_state_m_s = fast_max(st_.tas_state_m_s + tas_rate_in * dt_, kTasStateMin);
}

void Tecs::update_height(float altitude_sp_m) {
  // PX4's "2-point average" keeps its own output as the previous value, so it is a first-order
  // filter h = (d + h_prev) / 2. A previous value within 0.1 m of 0 counts as the first call and
  // is replaced by the demand; a non-finite demand holds the previous value.
  float h = hgt_sp_in_prev_;
  if (std::isfinite(altitude_sp_m)) {
    if (std::fabs(hgt_sp_in_prev_) < kHgtFirstCall) hgt_sp_in_prev_ = altitude_sp_m;
    h = 0.5F * (altitude_sp_m + hgt_sp_in_prev_);
  }
  hgt_sp_in_prev_ = h;
  // Rate limit to what the airframe can climb / sink.
  h = fast_clamp(h, hgt_sp_prev_ - config_.sink_rate_max_m_s * dt_,
                 hgt_sp_prev_ + config_.climb_rate_max_m_s * dt_);
  hgt_sp_prev_ = h;
  st_.hgt_sp_m = h;
  // First-order noise filter, then climb rate demand = P on height error + feed-forward of the
  // demand's own rate.
  st_.hgt_sp_adj_m = 0.1F * h + 0.9F * hgt_sp_adj_prev_;
  const float rate = (st_.hgt_sp_adj_m - vert_pos_) * config_.height_rate_p +
                     config_.height_rate_ff * (st_.hgt_sp_adj_m - hgt_sp_adj_prev_) / dt_;
  hgt_sp_adj_prev_ = st_.hgt_sp_adj_m;
  st_.hgt_rate_sp_m_s = fast_clamp(rate, -config_.sink_rate_max_m_s, config_.climb_rate_max_m_s);
}

void Tecs::update_throttle(const TecsInput& in, float cruise) {
  st_.ste_error = spe_sp_ - spe_ + ske_sp_ - ske_;
  float ste_rate_sp = fast_clamp(spe_rate_sp_ + ske_rate_sp_, ste_rate_min_, ste_rate_max_);
  st_.ste_rate_sp = ste_rate_sp;
  // First-order IIR against accelerometer noise.
  st_.ste_rate_error = 0.2F * (ste_rate_sp - spe_rate_ - ske_rate_) + 0.8F * st_.ste_rate_error;

  float thr = 0.0F;
  if (st_.underspeed) {
    thr = 1.0F;  // PX4: always full throttle to recover
    st_.throttle_predicted = 1.0F;
  } else {
    // Induced drag grows with load factor 1/cos(roll); cos(roll) from the body y axis' tilt.
    const float cos_phi = std::sqrt(in.r_nb(0, 1) * in.r_nb(0, 1) + in.r_nb(1, 1) * in.r_nb(1, 1));
    ste_rate_sp += config_.roll_to_throttle * (1.0F / fast_clamp(cos_phi, 0.1F, 1.0F) - 1.0F);

    // Feed-forward: cruise throttle gives zero energy rate, max/min throttle the limits.
    float predicted = 0.0F;
    if (ste_rate_sp >= 0.0F) {
      predicted = cruise + ste_rate_sp / ste_rate_max_ * (throttle_max_ - cruise);
    } else {
      predicted = cruise + ste_rate_sp / ste_rate_min_ * (throttle_min_ - cruise);
    }
    st_.throttle_predicted = predicted;

    const float ste_to_throttle = ste_to_throttle_;
    thr = (st_.ste_error + st_.ste_rate_error * config_.throttle_damping) * ste_to_throttle +
          predicted;
    thr = fast_clamp(thr, throttle_min_, throttle_max_);

    if (throttle_slew_) {
      const float step = dt_ * (throttle_max_ - throttle_min_) * config_.throttle_slew_per_s;
      thr = fast_clamp(thr, last_throttle_ - step, last_throttle_ + step);
    }
    // PX4 keeps the slew memory before the integrator is added (and not in underspeed).
    last_throttle_ = thr;

    if (config_.integrator_gain > 0.0F) {
      // Integrator may push 10 % past the limits so noise does not unwind it.
      const float integ_max = throttle_max_ - thr + 0.1F;
      const float integ_min = throttle_min_ - thr - 0.1F;
      st_.throttle_integ += st_.ste_error * config_.integrator_gain * dt_ * ste_to_throttle;
      if (st_.climbout) {
        // Start closed-loop throttle from full at the end of climbout (no transient drop).
        st_.throttle_integ = integ_max;
      } else {
        st_.throttle_integ = fast_clamp(st_.throttle_integ, integ_min, integ_max);
      }
    } else {
      st_.throttle_integ = 0.0F;
    }

    thr = airspeed_enabled_ ? thr + st_.throttle_integ : predicted;
    thr = fast_clamp(thr, throttle_min_, throttle_max_);
  }
  out_.throttle_sp = thr;
}

void Tecs::update_pitch() {
  const float wp = st_.spe_weight;
  const float wk = st_.ske_weight;
  const float seb_sp = spe_sp_ * wp - ske_sp_ * wk;
  const float seb_rate_sp = spe_rate_sp_ * wp - ske_rate_sp_ * wk;
  st_.seb_error = seb_sp - (spe_ * wp - ske_ * wk);
  st_.seb_rate_error = seb_rate_sp - (spe_rate_ * wp - ske_rate_ * wk);

  // d(SEB rate)/d(pitch) times the time constant: V g tau.
  const float tau = config_.time_const_s;
  const float climb_angle_to_seb_rate = st_.tas_state_m_s * tau * kGravity;

  if (config_.integrator_gain > 0.0F) {
    float integ_in = st_.seb_error * config_.integrator_gain;
    // While the last demand was saturated, only allow the integrator to unwind, at the loop's
    // own time constant.
    if (st_.pitch_sp_unclamped_rad > pitch_max_) {
      integ_in = fast_min(integ_in, fast_min((pitch_max_ - st_.pitch_sp_unclamped_rad) *
                                                 climb_angle_to_seb_rate / tau,
                                             0.0F));
    } else if (st_.pitch_sp_unclamped_rad < pitch_min_) {
      integ_in = fast_max(integ_in, fast_max((pitch_min_ - st_.pitch_sp_unclamped_rad) *
                                                 climb_angle_to_seb_rate / tau,
                                             0.0F));
    }
    st_.pitch_integ += integ_in * dt_;
  } else {
    st_.pitch_integ = 0.0F;
  }

  float seb_correction =
      st_.seb_error + st_.seb_rate_error * config_.pitch_damping + seb_rate_sp * tau;
  // Climbout: zero speed error gives the climbout minimum pitch, so the nose can rise at once.
  if (st_.climbout) seb_correction += pitch_min_ * climb_angle_to_seb_rate;

  st_.pitch_sp_unclamped_rad = (seb_correction + st_.pitch_integ) / climb_angle_to_seb_rate;
  float pitch = fast_clamp(st_.pitch_sp_unclamped_rad, pitch_min_, pitch_max_);
  // Vertical acceleration limit as a pitch rate limit: d(theta) <= a_max dt / V.
  const float step = dt_ * config_.vert_accel_limit_m_s2 / st_.tas_state_m_s;
  pitch = fast_clamp(pitch, last_pitch_ - step, last_pitch_ + step);
  last_pitch_ = pitch;
  out_.pitch_sp_rad = pitch;
}

}  // namespace fc
