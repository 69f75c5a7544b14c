// SPDX-License-Identifier: MIT
#pragma once
#include <string_view>

#include "shared/params/param_store.hpp"
#include "shared/rcac/rcac_attitude_config.hpp"

namespace fc {

/// Outcome of loading: on failure `param` names the offending parameter and `reason` says why.
struct RcacLoadResult {
  bool ok = true;
  std::string_view param;   ///< e.g. "FW_RCAC_PR_SIG"
  std::string_view reason;  ///< e.g. "sigma must be -1 or +1", "missing from the store"
};

/// Reads kRcacParams from `store` into `out`, validating each channel (validate-then-set: on
/// failure `out` is left untouched). Every parameter must be in the store.
RcacLoadResult load_rcac_config(const ParamStore& store, RcacAttitudeConfig& out);

}  // namespace fc
