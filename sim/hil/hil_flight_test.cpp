// SPDX-License-Identifier: MIT
#include "sim/hil/hil_flight.hpp"

#include <gtest/gtest.h>

#include "firmware/app/param_table.hpp"
#include "firmware/hil/hil_params.hpp"
#include "shared/params/param_store.hpp"
#include "sim/sitl/estimator_feed.hpp"

namespace {

TEST(HilFlight, FailureSwitchIsOnTheFirmwaresChannel) {
  // The parameter the firmware boots with, read as the parameter store gives it.
  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set_all(fw::kHilParamOverrides).error, fc::ParamError::None);
  const auto fw_af_rc_chan = static_cast<std::size_t>(params.get_int("FW_AF_RC_CHAN"));
  EXPECT_EQ(sim::hil::hil_failure_switch_channel(), fw_af_rc_chan);
  EXPECT_GE(fw_af_rc_chan, 5U) << "channels 1-4 are the sticks";
}

TEST(HilFlight, BoardEstimatorSettingsAreSitlsForTheSimulatedSensors) {
  // The boards' estimator (sensor mode) is set for the simulator's receivers as SITL's is.
  const fc::EkfConfig board = fw::hil_estimator_config();
  const fc::EkfConfig sitl = sim::sitl::ekf_config_for(sim::SensorSuite::Config{});
  EXPECT_EQ(board.gps_delay_us, sitl.gps_delay_us);
  EXPECT_EQ(board.airspeed_delay_us, sitl.airspeed_delay_us);
  EXPECT_EQ(board.baro_delay_us, sitl.baro_delay_us);
  EXPECT_EQ(board.mag_delay_us, sitl.mag_delay_us);
  EXPECT_NEAR(board.mag_declination_rad, sitl.mag_declination_rad, 1e-6F);
  EXPECT_EQ(fc::check(board), fc::EkfConfigError::None);
}

}  // namespace
