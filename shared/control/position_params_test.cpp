// SPDX-License-Identifier: MIT
// The position-control table: PX4 v1.10 names and defaults, loaders in SI units, validation.
#include "shared/control/position_params.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "shared/control/attitude_params.hpp"
#include "shared/control/mixer_params.hpp"

namespace {

constexpr float kDeg = std::numbers::pi_v<float> / 180.0F;

// The application joins the module tables: names must stay unique across all of them.
inline constexpr auto kAll = fc::join_param_tables(fc::kAttitudeParams, fc::kAttitudeModeParams,
                                                   fc::kMixerParams, fc::kPositionParams);
static_assert(fc::param_table_valid(kAll));

TEST(PositionParams, DefaultsLoadAsPx4V110InSiUnits) {
  fc::ParamStore store(kAll);
  const auto r = fc::position_config(store);
  ASSERT_TRUE(r.ok()) << fc::to_string(r.error) << " " << r.offending_name;
  const auto& c = r.config;
  EXPECT_FLOAT_EQ(c.l1.period_s, 20.0F);
  EXPECT_FLOAT_EQ(c.l1.damping, 0.75F);
  EXPECT_FLOAT_EQ(c.l1.roll_slew_max_rad_s, 90.0F * kDeg);
  EXPECT_FLOAT_EQ(c.l1.roll_limit_rad, 50.0F * kDeg);
  EXPECT_FLOAT_EQ(c.tecs.climb_rate_max_m_s, 5.0F);
  EXPECT_FLOAT_EQ(c.tecs.sink_rate_min_m_s, 2.0F);
  EXPECT_FLOAT_EQ(c.tecs.sink_rate_max_m_s, 5.0F);
  EXPECT_FLOAT_EQ(c.tecs.time_const_s, 5.0F);
  EXPECT_FLOAT_EQ(c.tecs.throttle_time_const_s, 8.0F);
  EXPECT_FLOAT_EQ(c.tecs.throttle_damping, 0.5F);
  EXPECT_FLOAT_EQ(c.tecs.integrator_gain, 0.1F);
  EXPECT_FLOAT_EQ(c.tecs.vert_accel_limit_m_s2, 7.0F);
  EXPECT_FLOAT_EQ(c.tecs.speed_omega_rad_s, 2.0F);
  EXPECT_FLOAT_EQ(c.tecs.roll_to_throttle, 15.0F);
  EXPECT_FLOAT_EQ(c.tecs.speed_weight, 1.0F);
  EXPECT_FLOAT_EQ(c.tecs.pitch_damping, 0.0F);
  EXPECT_FLOAT_EQ(c.tecs.height_rate_p, 0.05F);
  EXPECT_FLOAT_EQ(c.tecs.height_rate_ff, 0.8F);
  EXPECT_FLOAT_EQ(c.tecs.speed_rate_p, 0.02F);
  EXPECT_FLOAT_EQ(c.tecs.throttle_slew_per_s, 0.0F);
  EXPECT_FALSE(c.launch.enabled);
  EXPECT_FLOAT_EQ(c.launch.accel_threshold_m_s2, 30.0F);
  EXPECT_FLOAT_EQ(c.launch.time_threshold_s, 0.05F);
  EXPECT_FLOAT_EQ(c.launch.motor_delay_s, 0.0F);
  EXPECT_FLOAT_EQ(c.launch.pitch_max_prethrottle_rad, 30.0F * kDeg);
  EXPECT_FLOAT_EQ(c.mission.acceptance_radius_m, 10.0F);
  EXPECT_FLOAT_EQ(c.mission.loiter_radius_m, 50.0F);
  EXPECT_FLOAT_EQ(c.mission.alt_acceptance_m, 10.0F);
  EXPECT_FLOAT_EQ(c.mission.takeoff_alt_m, 25.0F);
  EXPECT_FLOAT_EQ(c.mission.rtl_return_alt_m, 100.0F);   // rc.fw_defaults
  EXPECT_FLOAT_EQ(c.mission.rtl_descend_alt_m, 100.0F);  // rc.fw_defaults
  EXPECT_FLOAT_EQ(c.ground_speed_min_m_s, 5.0F);         // FW_GND_SPD_MIN
  EXPECT_FLOAT_EQ(c.airspeed_min_m_s, 10.0F);
  EXPECT_FLOAT_EQ(c.airspeed_trim_m_s, 15.0F);
  EXPECT_FLOAT_EQ(c.airspeed_max_m_s, 20.0F);
  EXPECT_FLOAT_EQ(c.throttle_min, 0.0F);
  EXPECT_FLOAT_EQ(c.throttle_max, 1.0F);
  EXPECT_FLOAT_EQ(c.throttle_cruise, 0.6F);
  EXPECT_FLOAT_EQ(c.throttle_idle, 0.15F);
  EXPECT_FLOAT_EQ(c.pitch_min_rad, -45.0F * kDeg);
  EXPECT_FLOAT_EQ(c.pitch_max_rad, 45.0F * kDeg);
  EXPECT_FLOAT_EQ(c.climbout_diff_m, 10.0F);
  EXPECT_FLOAT_EQ(c.takeoff_pitch_min_rad, 10.0F * kDeg);
  EXPECT_FLOAT_EQ(c.takeoff_nav_alt_m, 5.0F);
}

TEST(PositionParams, StructDefaultsMatchTheTable) {
  // The controllers' default-constructed configs (used by tests and before the first load) must be
  // the same numbers as the table.
  fc::ParamStore store(kAll);
  const auto c = fc::position_config(store).config;
  const fc::PositionControllerConfig d{};
  EXPECT_FLOAT_EQ(c.l1.period_s, d.l1.period_s);
  EXPECT_FLOAT_EQ(c.l1.roll_slew_max_rad_s, d.l1.roll_slew_max_rad_s);
  EXPECT_FLOAT_EQ(c.l1.roll_limit_rad, d.l1.roll_limit_rad);
  EXPECT_FLOAT_EQ(c.tecs.speed_rate_p, d.tecs.speed_rate_p);
  EXPECT_FLOAT_EQ(c.tecs.height_rate_ff, d.tecs.height_rate_ff);
  EXPECT_FLOAT_EQ(c.tecs.roll_to_throttle, d.tecs.roll_to_throttle);
  EXPECT_EQ(c.launch.enabled, d.launch.enabled);
  EXPECT_FLOAT_EQ(c.launch.pitch_max_prethrottle_rad, d.launch.pitch_max_prethrottle_rad);
  EXPECT_FLOAT_EQ(c.mission.takeoff_alt_m, d.mission.takeoff_alt_m);
  EXPECT_FLOAT_EQ(c.pitch_min_rad, d.pitch_min_rad);
  EXPECT_FLOAT_EQ(c.takeoff_pitch_min_rad, d.takeoff_pitch_min_rad);
  EXPECT_FLOAT_EQ(c.takeoff_roll_limit_rad, d.takeoff_roll_limit_rad);
}

TEST(PositionParams, ChangedValuesAreConverted) {
  fc::ParamStore store(kAll);
  ASSERT_EQ(store.set("FW_L1_PERIOD", 16.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_R_LIM", 40.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("LAUN_ALL_ON", 1.0F), fc::ParamError::None);
  ASSERT_EQ(store.set("FW_P_LIM_MIN", -30.0F), fc::ParamError::None);
  const auto r = fc::position_config(store);
  ASSERT_TRUE(r.ok());
  EXPECT_FLOAT_EQ(r.config.l1.period_s, 16.0F);
  EXPECT_FLOAT_EQ(r.config.l1.roll_limit_rad, 40.0F * kDeg);
  EXPECT_TRUE(r.config.launch.enabled);
  EXPECT_FLOAT_EQ(r.config.pitch_min_rad, -30.0F * kDeg);
  // Out of the table's bounds: rejected by the store, nothing changes.
  EXPECT_EQ(store.set("FW_R_LIM", 80.0F), fc::ParamError::OutOfRange);
  EXPECT_FLOAT_EQ(store.get("FW_R_LIM"), 40.0F);
}

TEST(PositionParams, MissingAirspeedTableIsNamed) {
  fc::ParamStore store(fc::kPositionParams);  // without kAttitudeParams
  const auto r = fc::position_config(store);
  EXPECT_EQ(r.error, fc::PositionConfigError::MissingParam);
  EXPECT_EQ(r.offending_name, "FW_AIRSPD_MIN");
  EXPECT_FLOAT_EQ(r.config.l1.period_s, 20.0F);  // defaults on error
}

TEST(PositionParams, InconsistentOrdersAreRejected) {
  {
    fc::ParamStore store(kAll);
    ASSERT_EQ(store.set("FW_AIRSPD_TRIM", 25.0F), fc::ParamError::None);  // above MAX 20
    const auto r = fc::position_config(store);
    EXPECT_EQ(r.error, fc::PositionConfigError::AirspeedOrder);
    EXPECT_EQ(r.offending_name, "FW_AIRSPD_TRIM");
  }
  {
    fc::ParamStore store(kAll);
    ASSERT_EQ(store.set("FW_THR_MAX", 0.5F), fc::ParamError::None);  // below CRUISE 0.6
    EXPECT_EQ(fc::position_config(store).error, fc::PositionConfigError::ThrottleOrder);
    EXPECT_EQ(fc::position_config(store).offending_name, "FW_THR_CRUISE");
  }
  {
    fc::ParamStore store(kAll);
    ASSERT_EQ(store.set("FW_T_SINK_MIN", 5.0F), fc::ParamError::None);
    ASSERT_EQ(store.set("FW_T_SINK_MAX", 3.0F), fc::ParamError::None);
    EXPECT_EQ(fc::position_config(store).error, fc::PositionConfigError::SinkOrder);
  }
  {
    fc::ParamStore store(kAll);
    ASSERT_EQ(store.set("RTL_RETURN_ALT", 20.0F), fc::ParamError::None);  // below DESCEND 100
    EXPECT_EQ(fc::position_config(store).error, fc::PositionConfigError::RtlOrder);
  }
}

}  // namespace
