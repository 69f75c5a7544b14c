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
    alpha_[i] = ch_[i].running() && rcac_axis_has_alpha(i) ? cfg_.channel[i].alpha : 1.0F;
  }
}

template <RcacAxis kAxis>
float RcacAttitudeAugmentation::step_axis(const RcacLoopInput& in, float dt, bool enabled) {
  constexpr std::size_t i = index_of(kAxis);
  const bool on = enabled && switched_on_[i];
  // The mixing weight of this tick: the configured alpha while the channel runs, else 1.
  if constexpr (rcac_axis_has_alpha(i)) alpha_[i] = on ? cfg_.channel[i].alpha : 1.0F;
  return ch_[i].step(in.error, in.setpoint, dt, on);
}

AngleAugmentation RcacAttitudeAugmentation::angle_step(const RcacAngleInput& in) {
  AngleAugmentation out;
  out.u_phi = step_axis<RcacAxis::RollAngle>(in.roll, in.dt_s, in.enabled);
  out.u_theta = step_axis<RcacAxis::PitchAngle>(in.pitch, in.dt_s, in.enabled);
  return out;
}

RateAugment RcacAttitudeAugmentation::rate_step(const RcacRateInput& in) {
  RateAugment out;
  out.u_p = step_axis<RcacAxis::RollRate>(in.p, in.dt_s, in.enabled);
  out.u_q = step_axis<RcacAxis::PitchRate>(in.q, in.dt_s, in.enabled);
  out.u_r = step_axis<RcacAxis::YawRate>(in.r, in.dt_s, in.enabled);
  return out;
}

}  // namespace fc
