// SPDX-License-Identifier: MIT
#include "firmware/app/app_config.hpp"

#include "shared/control/attitude_params.hpp"
#include "shared/control/mixer_params.hpp"
#include "shared/control/position_params.hpp"
#include "shared/rcac/rcac_config_loader.hpp"

namespace fw {

AppConfigResult load_app_config(const fc::ParamStore& store) {
  AppConfigResult r;
  if (const auto a = fc::attitude_config(store); a.error != fc::AttitudeConfigError::None) {
    return {{}, a.offending_name, fc::to_string(a.error)};
  } else {
    r.config.attitude = a.config;
  }
  if (const auto m = fc::mixer_config(store); m.error != fc::MixerConfigError::None) {
    return {{}, m.offending_name, fc::to_string(m.error)};
  } else {
    r.config.mixer = m.mixer;
    r.config.pwm = m.pwm;
  }
  if (const auto p = fc::position_config(store); !p.ok()) {
    return {{}, p.offending_name, fc::to_string(p.error)};
  } else {
    r.config.position = p.config;
  }
  if (const auto f = fc::load_failure_config(store); !f.ok()) {
    return {{}, f.param, fc::to_string(f.error)};
  } else {
    r.config.failure = f.config;
  }
  if (const auto f = fc::load_sensor_failure_config(store, r.config.failure); !f.ok()) {
    return {{}, f.param, fc::to_string(f.error)};
  } else {
    r.config.sensor_failure = f.config;
  }
  if (const auto f = fc::load_failsafe_config(store); !f.ok()) {
    return {{}, f.param, fc::to_string(f.error)};
  } else {
    r.config.failsafe = f.config;
  }
  if (const auto g = fc::load_geofence_config(store); !g.ok()) {
    return {{}, g.param, fc::to_string(g.error)};
  } else {
    r.config.geofence = g.config;
  }
  if (const auto g = fc::load_gps_failure_config(store); !g.ok()) {
    return {{}, g.param, fc::to_string(g.error)};
  } else {
    r.config.gps_failure = g.config;
  }
  if (const auto c = fc::load_rcac_config(store, r.config.rcac); !c.ok) {
    return {{}, c.param, c.reason};
  }
  return r;
}

}  // namespace fw
