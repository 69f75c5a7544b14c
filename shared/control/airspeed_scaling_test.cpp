// SPDX-License-Identifier: MIT
#include "shared/control/airspeed_scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

const fc::AirspeedLimits kLimits{10.0F, 15.0F, 20.0F};  // PX4 v1.10 defaults

TEST(AirspeedScaling, InsideRangeIsTrimOverIas) {
  // S = 15 / 12 = 1.25
  const auto s = fc::airspeed_scaling(12.0F, true, true, kLimits);
  EXPECT_FLOAT_EQ(s.scaler, 1.25F);
  EXPECT_FLOAT_EQ(s.airspeed_mps, 12.0F);
  EXPECT_FLOAT_EQ(fc::airspeed_scaling(15.0F, true, true, kLimits).scaler, 1.0F);
}

TEST(AirspeedScaling, ClampedToMinAndMax) {
  // IAS 4 -> 10: S = 1.5; IAS 30 -> 20: S = 0.75. The airspeed itself is not clamped.
  const auto slow = fc::airspeed_scaling(4.0F, true, true, kLimits);
  EXPECT_FLOAT_EQ(slow.scaler, 1.5F);
  EXPECT_FLOAT_EQ(slow.airspeed_mps, 4.0F);
  EXPECT_FLOAT_EQ(fc::airspeed_scaling(30.0F, true, true, kLimits).scaler, 0.75F);
}

TEST(AirspeedScaling, MeasuredIasHasAHalfMetrePerSecondFloor) {
  // PX4 fw_att_control: airspeed = max(0.5, IAS) before the scaler (S = trim / max(IAS, min)).
  const auto s = fc::airspeed_scaling(0.1F, true, true, kLimits);
  EXPECT_FLOAT_EQ(s.airspeed_mps, 0.5F);
  EXPECT_FLOAT_EQ(s.scaler, 1.5F);
  EXPECT_FLOAT_EQ(fc::airspeed_scaling(-3.0F, true, true, kLimits).airspeed_mps, 0.5F);
}

TEST(AirspeedScaling, UnusableAirspeedFliesAtTrim) {
  for (const auto& s : {fc::airspeed_scaling(12.0F, false, true, kLimits),
                        fc::airspeed_scaling(12.0F, true, false, kLimits),
                        fc::airspeed_scaling(std::nanf(""), true, true, kLimits),
                        fc::airspeed_scaling(INFINITY, true, true, kLimits)}) {
    EXPECT_FLOAT_EQ(s.scaler, 1.0F);
    EXPECT_FLOAT_EQ(s.airspeed_mps, 15.0F);
  }
}

}  // namespace
