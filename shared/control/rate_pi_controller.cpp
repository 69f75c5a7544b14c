// SPDX-License-Identifier: MIT
#include "shared/control/rate_pi_controller.hpp"

#include <algorithm>
#include <cmath>

namespace fc {

float RatePiController::update(float rate_sp, float rate, float scaler, float dt_s,
                               bool lock_integrator) {
  if (!(std::isfinite(rate_sp) && std::isfinite(rate) && std::isfinite(scaler))) {
    ++nonfinite_inputs_;
    return std::clamp(last_output_, -1.0F, 1.0F);
  }
  // !(dt > 0) also catches a NaN dt.
  const bool lock = lock_integrator || !(dt_s > 0.0F) || dt_s > kIntegratorLockDtS;
  rate_error_ = rate_sp - rate;

  if (!lock && gains_.i > 0.0F) {
    float di = rate_error_ * dt_s * scaler;
    // Anti-windup: while the actuator is saturated, only let the integrator move toward centre.
    if (last_output_ < -1.0F) {
      di = std::max(di, 0.0F);
    } else if (last_output_ > 1.0F) {
      di = std::min(di, 0.0F);
    }
    integrator_ = std::clamp(integrator_ + di * gains_.i, -gains_.imax, gains_.imax);
  }

  // Surface effectiveness grows with dynamic pressure: FF scales with 1/V, the P term with 1/V^2.
  last_output_ =
      rate_sp * gains_.ff * scaler + rate_error_ * gains_.p * scaler * scaler + integrator_;
  if (!std::isfinite(last_output_)) {
    ++nonfinite_outputs_;
    integrator_ = 0.0F;
    last_output_ = 0.0F;
  }
  return std::clamp(last_output_, -1.0F, 1.0F);
}

}  // namespace fc
