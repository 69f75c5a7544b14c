// SPDX-License-Identifier: MIT
#include "shared/failsafe/failsafe_config.hpp"

#include <cmath>

#include "shared/failsafe/failsafe_params.hpp"

namespace fc {
namespace {

std::uint32_t seconds_to_us(float s) {
  return static_cast<std::uint32_t>(std::lround(s * 1.0e6F));
}

bool flown(std::int32_t action) {
  return action != static_cast<std::int32_t>(LinkLossAction::AutoRecover);
}

}  // namespace

std::string_view to_string(FailsafeConfigError e) {
  switch (e) {
    case FailsafeConfigError::None:
      return "ok";
    case FailsafeConfigError::MissingParam:
      return "parameter missing from the store";
    case FailsafeConfigError::ActionNotFlown:
      return "4 (auto-recovery) is not flown by this application; use 0, 1, 2, 3, 5 or 6";
  }
  return "?";
}

FailsafeConfigResult load_failsafe_config(const ParamStore& params) {
  FailsafeConfigResult r;
  for (const ParamDef& d : kFailsafeParams) {
    if (!params.find(d.name)) return {{}, FailsafeConfigError::MissingParam, d.name};
  }
  FailsafeConfig& c = r.config;
  c.rc_loss_timeout_us = seconds_to_us(params.get("COM_RC_LOSS_T"));
  c.dl_loss_timeout_us = static_cast<std::uint32_t>(params.get_int("COM_DL_LOSS_T")) * 1'000'000U;
  const std::int32_t rcl = params.get_int("NAV_RCL_ACT");
  const std::int32_t dll = params.get_int("NAV_DLL_ACT");
  if (!flown(rcl)) return {{}, FailsafeConfigError::ActionNotFlown, "NAV_RCL_ACT"};
  if (!flown(dll)) return {{}, FailsafeConfigError::ActionNotFlown, "NAV_DLL_ACT"};
  c.rc_loss_action = static_cast<LinkLossAction>(rcl);
  c.dl_loss_action = static_cast<LinkLossAction>(dll);
  c.rc_fails_thr_us = static_cast<std::uint16_t>(params.get_int("RC_FAILS_THR"));
  const std::int32_t ch = params.get_int("RC_MAP_FAILSAFE");
  c.rc_fails_channel = ch == 0 ? kThrottleChannel : static_cast<std::uint8_t>(ch);
  c.state_loss_timeout_us = seconds_to_us(params.get("FW_FS_STATE_T"));
  return r;
}

}  // namespace fc
