// SPDX-License-Identifier: MIT
#include "sim/hil/hil_flight.hpp"

#include <gtest/gtest.h>

#include "firmware/app/param_table.hpp"
#include "firmware/hil/hil_params.hpp"
#include "shared/params/param_store.hpp"

namespace {

TEST(HilFlight, FailureSwitchIsOnTheFirmwaresChannel) {
  // The parameter the firmware boots with, read as the parameter store gives it.
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set_all(fw::kHilParamOverrides).error, fc::ParamError::None);
  const auto fw_af_rc_chan = static_cast<std::size_t>(params.get_int("FW_AF_RC_CHAN"));
  EXPECT_EQ(sim::hil::hil_failure_switch_channel(), fw_af_rc_chan);
  EXPECT_GE(fw_af_rc_chan, 5U) << "channels 1-4 are the sticks";
}

}  // namespace
