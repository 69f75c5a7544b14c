// SPDX-License-Identifier: MIT
#include "sim/sitl/scenario.hpp"

#include <stdexcept>

#include "firmware/app/param_table.hpp"
#include "shared/control/mixer_params.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"

namespace sim::sitl {

fc::PwmConfig default_servo_pwm() {
  fc::ParamStore params{fw::kParamTable};
  // The default airframe's overrides (none is a PWM_AUX_* one); the table's own values.
  const bool set = params.set_all(sitl_param_overrides()).error == fc::ParamError::None;
  const fc::MixerParamsResult r = fc::mixer_config(params);
  if (!set || r.error != fc::MixerConfigError::None)
    throw std::logic_error("the default parameters make no PWM stage");
  return r.pwm;
}

}  // namespace sim::sitl
