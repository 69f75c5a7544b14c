// SPDX-License-Identifier: MIT
#include "shared/rcac/rcac_attitude_augmentation.hpp"

#include "shared/rcac/rcac_params.hpp"

namespace fc {

RcacConfigError RcacAttitudeAugmentation::configure(const RcacAttitudeConfig& c,
                                                    RcacAxis* bad_axis) {
  for (std::size_t i = 0; i < kRcacAxisCount; ++i) {
    const RcacConfigError err = validate(c.channel[i].rcac);
    const float alpha = c.channel[i].alpha;
    const bool alpha_ok = rcac_finite(alpha) && alpha >= 0.0F && alpha <= 1.0F;
    if (err != RcacConfigError::None || !alpha_ok) {
      if (bad_axis != nullptr) *bad_axis = static_cast<RcacAxis>(i);
      return err != RcacConfigError::None ? err : RcacConfigError::Alpha;
    }
  }
  cfg_ = c;
  for (std::size_t i = 0; i < kRcacAxisCount; ++i) (void)ch_[i].configure(c.channel[i].rcac);
  derive();
  return RcacConfigError::None;
}

void RcacAttitudeAugmentation::derive() {
  for (std::size_t i = 0; i < kRcacAxisCount; ++i) {
    switched_on_[i] = cfg_.enabled && cfg_.channel[i].enabled;
    alpha_[i] = active_[i] && rcac_axis_has_alpha(i) ? cfg_.channel[i].alpha : 1.0F;
  }
}

float RcacAttitudeAugmentation::step_axis(RcacAxis axis, float e, float r, float dt, bool enabled) {
  const std::size_t i = index_of(axis);
  const bool on = enabled && switched_on_[i];
  active_[i] = on;
  // The mixing weight of this tick: the configured alpha while the channel runs, else 1.
  alpha_[i] = on && rcac_axis_has_alpha(i) ? cfg_.channel[i].alpha : 1.0F;
  return ch_[i].step(e, r, dt, on);
}

AngleAugment RcacAttitudeAugmentation::angle_step(float e_roll, float r_roll, float e_pitch,
                                                  float r_pitch, float dt, bool enabled) {
  AngleAugment out;
  out.u_phi = step_axis(RcacAxis::RollAngle, e_roll, r_roll, dt, enabled);
  out.u_theta = step_axis(RcacAxis::PitchAngle, e_pitch, r_pitch, dt, enabled);
  return out;
}

RateAugment RcacAttitudeAugmentation::rate_step(float e_p, float r_p, float e_q, float r_q,
                                                float e_r, float r_r, float dt, bool enabled) {
  RateAugment out;
  out.u_p = step_axis(RcacAxis::RollRate, e_p, r_p, dt, enabled);
  out.u_q = step_axis(RcacAxis::PitchRate, e_q, r_q, dt, enabled);
  out.u_r = step_axis(RcacAxis::YawRate, e_r, r_r, dt, enabled);
  return out;
}

}  // namespace fc
