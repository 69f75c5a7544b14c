// SPDX-License-Identifier: MIT
#include "shared/rcac/rcac_config_loader.hpp"

#include <cmath>
#include <cstdint>

#include "shared/rcac/rcac_params.hpp"

namespace fc {
namespace {

/// Which parameter a channel config error comes from.
RcacParamField field_of(RcacConfigError e) {
  switch (e) {
    case RcacConfigError::P0:
      return RcacParamField::P0;
    case RcacConfigError::Re:
      return RcacParamField::Re;
    case RcacConfigError::Ru:
      return RcacParamField::Ru;
    case RcacConfigError::Lambda:
      return RcacParamField::Lam;
    case RcacConfigError::Sigma:
      return RcacParamField::Sig;
    case RcacConfigError::Terms:
      return RcacParamField::Trm;
    case RcacConfigError::UMax:
      return RcacParamField::Umx;
    case RcacConfigError::NuMax:
      return RcacParamField::Imx;
    case RcacConfigError::Alpha:
      return RcacParamField::Alf;
    case RcacConfigError::None:
    case RcacConfigError::Rho0:
      break;
  }
  return RcacParamField::Sw;
}

}  // namespace

RcacLoadResult load_rcac_config(const ParamStore& store, RcacAttitudeConfig& out) {
  // Every name must resolve before anything is read.
  for (const ParamDef& d : kRcacParams) {
    if (!store.find(d.name).has_value()) return {false, d.name, "missing from the parameter store"};
  }
  RcacAttitudeConfig c;
  c.enabled = store.get_int(kRcacParams[0].name) != 0;
  for (std::size_t a = 0; a < kRcacAxisCount; ++a) {
    auto value = [&](RcacParamField f) {
      return store.get(kRcacParams[rcac_param_index(a, f)].name);
    };
    RcacChannelSettings& s = c.channel[a];
    s.enabled = value(RcacParamField::Sw) != 0.0F;
    s.alpha = rcac_axis_has_alpha(a) ? value(RcacParamField::Alf) : 1.0F;  // angle loops: none
    s.rcac.p0 = value(RcacParamField::P0);
    s.rcac.r_e = value(RcacParamField::Re);
    s.rcac.r_u = value(RcacParamField::Ru);
    s.rcac.lambda = value(RcacParamField::Lam);
    s.rcac.sigma = static_cast<std::int8_t>(std::lround(value(RcacParamField::Sig)));
    s.rcac.terms = static_cast<std::uint8_t>(std::lround(value(RcacParamField::Trm)));
    s.rcac.u_max = value(RcacParamField::Umx);
    s.rcac.nu_max = value(RcacParamField::Imx);

    RcacConfigError err = validate(s.rcac);
    if (err == RcacConfigError::None && !(s.alpha >= 0.0F && s.alpha <= 1.0F)) {
      err = RcacConfigError::Alpha;
    }
    if (err != RcacConfigError::None) {
      return {false, kRcacParams[rcac_param_index(a, field_of(err))].name, to_string(err)};
    }
  }
  out = c;
  return {};
}

}  // namespace fc
