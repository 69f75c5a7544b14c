// SPDX-License-Identifier: MIT
// Expected values from PX4 v1.10's TECS laws (ECL tecs.cpp), v1.10 defaults, dt 0.02 s:
//   STE_rate_max = 5 g = 49.03325, STE_rate_min = -2 g = -19.6133 (J/kg/s)
//   STE_to_throttle = 1 / (8 * (49.03325 + 19.6133)) = 1 / 549.1724
//   pitch gain denominator V tau g = 15 * 5 * 9.80665 = 735.49875 at 15 m/s
// The first update initialises every state from the measurement and then runs the laws once.
#include "shared/control/tecs.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace {

constexpr float kG = 9.80665F;
constexpr float kDt = 0.02F;
constexpr float kSteToThr = 1.0F / (8.0F * 7.0F * kG);  // 8 * (5 g + 2 g)
constexpr float kDeg = std::numbers::pi_v<float> / 180.0F;

fc::TecsInput level(float alt, float eas) {
  fc::TecsInput in;
  in.altitude_m = alt;
  in.climb_rate_m_s = 0.0F;
  in.airspeed_eas_m_s = eas;
  in.airspeed_valid = true;
  in.in_air = true;
  return in;
}

fc::TecsDemand demand(float alt_sp, float eas_sp = 15.0F) {
  fc::TecsDemand d;
  d.altitude_sp_m = alt_sp;
  d.airspeed_sp_m_s = eas_sp;
  return d;
}

TEST(Tecs, SteadyStateGivesCruiseThrottleAndZeroPitch) {
  fc::Tecs t;
  const auto out = t.update(level(100, 15), demand(100), kDt);
  EXPECT_NEAR(out.throttle_sp, 0.6F, 1e-6F);  // FW_THR_CRUISE
  EXPECT_NEAR(out.pitch_sp_rad, 0.0F, 1e-6F);
  EXPECT_FALSE(t.status().underspeed);
}

TEST(Tecs, ClimbStep) {
  // Height 100, demand 150. Average (150 + 100)/2 = 125, rate-limited to 100 + 5 * 0.02 = 100.1;
  // low-pass 0.1 * 100.1 + 0.9 * 100 = 100.01; hdot_sp = 0.01 * 0.05 + 0.8 * 0.01 / 0.02 = 0.4005.
  // STE_err = 0.01 g = 0.0980665; STE_rate_sp = 0.4005 g = 3.92756; STE_rate_err = 0.2 * 3.92756.
  // Throttle: predicted 0.6 + (0.4005 / 5) * 0.4 = 0.63204;
  //   + (0.0980665 + 0.5 * 0.785513) / 549.1724 = 0.00089375; integrator adds 3.6e-7.
  // Pitch: SEB_err 0.0980665, SEB_rate_sp 3.92756, correction 0.0980665 + 5 * 3.92756 = 19.73587,
  //   integrator 0.1 * 0.0980665 * 0.02 = 1.96e-4 -> unclamped (19.73607) / 735.49875 = 0.026834,
  //   slew FW_T_VERT_ACC dt / V = 7 * 0.02 / 15 = 0.0093333 from 0.
  fc::Tecs t;
  const auto out = t.update(level(100, 15), demand(150), kDt);
  const auto& s = t.status();
  EXPECT_NEAR(s.hgt_sp_m, 100.1F, 1e-4F);
  EXPECT_NEAR(s.hgt_sp_adj_m, 100.01F, 1e-4F);
  EXPECT_NEAR(s.hgt_rate_sp_m_s, 0.4005F, 1e-4F);
  EXPECT_NEAR(s.ste_error, 0.01F * kG, 2e-3F);
  EXPECT_NEAR(s.ste_rate_error, 0.2F * 0.4005F * kG, 1e-3F);
  EXPECT_NEAR(s.throttle_predicted, 0.63204F, 1e-5F);
  EXPECT_NEAR(out.throttle_sp, 0.63204F + (0.0980665F + 0.5F * 0.785513F) * kSteToThr, 2e-5F);
  EXPECT_NEAR(s.pitch_sp_unclamped_rad, (19.73587F + 1.96133e-4F) / 735.49875F, 1e-5F);
  EXPECT_NEAR(out.pitch_sp_rad, 7.0F * kDt / 15.0F, 1e-6F);
}

TEST(Tecs, DescentStepIsTheMirror) {
  // Demand 50 from 100: hdot_sp = -0.4005, STE_rate_sp = -3.92756 within the -2 g limit.
  // Predicted 0.6 + (-0.4005 g / -2 g) * (0 - 0.6) = 0.6 - 0.20025 * 0.6 = 0.47985.
  fc::Tecs t;
  const auto out = t.update(level(100, 15), demand(50), kDt);
  EXPECT_NEAR(t.status().hgt_rate_sp_m_s, -0.4005F, 1e-4F);
  // (float rounding of the 0.01 m height increments near 100 m costs about 3e-5 here)
  EXPECT_NEAR(t.status().throttle_predicted, 0.47985F, 1e-4F);
  EXPECT_NEAR(out.throttle_sp, 0.47985F - (0.0980665F + 0.5F * 0.785513F) * kSteToThr, 1e-4F);
  EXPECT_NEAR(t.status().pitch_sp_unclamped_rad, -(19.73587F + 1.96133e-4F) / 735.49875F, 1e-5F);
  EXPECT_NEAR(out.pitch_sp_rad, -7.0F * kDt / 15.0F, 1e-6F);
}

TEST(Tecs, WithoutAirspeedThrottleIsFeedForwardOnly) {
  // No sensor: throttle = predicted (0.63204 as in ClimbStep); speed weight 0 -> SPE weight 2:
  // SEB_err 2 * 0.0980665, SEB_rate_sp 2 * 3.92756, correction 0.196133 + 39.2756 = 39.47173,
  // integrator 0.1 * 0.196133 * 0.02 = 3.92e-4; V is the demanded 15 m/s.
  fc::Tecs t;
  auto in = level(100, 0.0F);
  in.airspeed_valid = false;
  const auto out = t.update(in, demand(150), kDt);
  EXPECT_NEAR(out.throttle_sp, 0.63204F, 1e-5F);
  EXPECT_NEAR(t.status().spe_weight, 2.0F, 0.0F);
  EXPECT_NEAR(t.status().pitch_sp_unclamped_rad, (39.47173F + 3.92266e-4F) / 735.49875F, 2e-5F);
}

TEST(Tecs, UnderspeedForcesFullThrottleAndSpeedPriority) {
  // PX4 _detect_underspeed reads the previous output throttle, 0 on the first step in the air:
  // step 1 is not underspeed although EAS 8 < 0.9 * FW_AIRSPD_MIN = 9. Step 1 (w = 1):
  // STE_err = 0.5 (15^2 - 8^2) = 80.5 -> throttle = 0.95 + ... + 80.5 / 549.17 > 1 -> 1.
  // Step 2: throttle 1 >= 0.95: underspeed. Throttle 1; weights SKE 2 / SPE 0; speed demand V_min
  // = 10. With the integrator off: SEB_err = -2 (50 - 32) = -36, TAS_rate_sp = (10 - 8) * 0.02 =
  // 0.04, SEB_rate_sp = -2 * 8 * 0.04 = -0.64, correction = -36 + 5 * (-0.64) = -39.2,
  // pitch_unc = -39.2 / (8 * 5 * g) = -0.099932; the pitch slews 7 dt / 8 per step from 0.
  fc::TecsConfig c;
  c.integrator_gain = 0.0F;
  fc::Tecs t(c);
  auto d = demand(100);
  d.throttle_cruise = 0.95F;
  const auto first = t.update(level(100, 8), d, kDt);
  EXPECT_FALSE(t.status().underspeed);
  EXPECT_NEAR(first.throttle_sp, 1.0F, 0.0F);
  const auto out = t.update(level(100, 8), d, kDt);
  EXPECT_TRUE(t.status().underspeed);
  EXPECT_NEAR(out.throttle_sp, 1.0F, 0.0F);
  EXPECT_NEAR(t.status().ske_weight, 2.0F, 0.0F);
  EXPECT_NEAR(t.status().tas_sp_adj_m_s, 10.0F, 1e-6F);
  EXPECT_NEAR(t.status().pitch_sp_unclamped_rad, -39.2F / (8.0F * 5.0F * kG), 1e-5F);
  EXPECT_NEAR(out.pitch_sp_rad, -2.0F * 7.0F * kDt / 8.0F, 1e-6F);
}

TEST(Tecs, NoUnderspeedAtLowThrottle) {
  // Same slow airspeed on the first step: the previous throttle is 0 < 0.95 * max.
  fc::Tecs t;
  t.update(level(100, 8), demand(100), kDt);
  EXPECT_FALSE(t.status().underspeed);
}

TEST(Tecs, PitchAndThrottleLimitsAndIntegratorAntiWindup) {
  // Large climb demand with the aircraft held at 100 m: pitch saturates at FW_P_LIM_MAX (set to
  // 5 deg) and throttle at 1. While the unclamped pitch exceeds the limit, the integrator may only
  // decrease.
  fc::Tecs t;
  auto d = demand(400);
  d.pitch_max_rad = 5.0F * kDeg;
  float integ_at_sat = 0.0F;
  bool saturated = false;
  for (int i = 0; i < 1500; ++i) {
    const auto out = t.update(level(100, 15), d, kDt);
    EXPECT_LE(out.pitch_sp_rad, 5.0F * kDeg + 1e-7F);
    EXPECT_LE(out.throttle_sp, 1.0F);
    if (!saturated && t.status().pitch_sp_unclamped_rad > 5.0F * kDeg) {
      saturated = true;
      integ_at_sat = t.status().pitch_integ;
    }
  }
  ASSERT_TRUE(saturated);
  EXPECT_NEAR(t.output().pitch_sp_rad, 5.0F * kDeg, 1e-6F);
  EXPECT_NEAR(t.output().throttle_sp, 1.0F, 1e-6F);
  EXPECT_LE(t.status().pitch_integ, integ_at_sat + 1e-4F);
  // Height demand rate: 5 m/s limit (FW_T_CLMB_MAX) on the setpoint ramp.
  EXPECT_NEAR(t.status().hgt_rate_sp_m_s, 5.0F, 1e-4F);
}

TEST(Tecs, UncommandedDescentRecovery) {
  // Step 1 at the demand. Step 2: the aircraft is 30 m low and sinking: STE_err = 30 g = 294 J/kg,
  // throttle saturates at 1. Step 3 sees STE_err > 200, STE rate < 0, throttle >= 0.9: recovery,
  // speed demand = V_min. It ends once the energy error is negative.
  fc::Tecs t;
  t.update(level(100, 15), demand(100), kDt);
  auto low = level(70, 15);
  low.climb_rate_m_s = -5.0F;
  t.update(low, demand(100), kDt);
  EXPECT_FALSE(t.status().uncommanded_descent);
  EXPECT_NEAR(t.status().ste_error, 30.0F * kG, 1.0F);
  EXPECT_NEAR(t.output().throttle_sp, 1.0F, 1e-6F);
  t.update(low, demand(100), kDt);
  EXPECT_TRUE(t.status().uncommanded_descent);
  EXPECT_NEAR(t.status().tas_sp_adj_m_s, 10.0F, 1e-6F);
  auto high = level(130, 15);
  t.update(high, demand(100), kDt);  // error goes negative here
  t.update(high, demand(100), kDt);  // and recovery ends here
  EXPECT_FALSE(t.status().uncommanded_descent);
}

TEST(Tecs, ClimboutPinsThrottleAndBiasesPitch) {
  // Climbout: throttle floor = max - 0.01; the height demand tracks the aircraft; weights SKE 2
  // (speed only): with speed on target the pitch demand is the climbout minimum 10 deg plus the
  // integrator / (V tau g). Integrator: step 1 adds 0.1 * 0.01 g * 0.02 = 1.96133e-4; on step 2
  // the previous unclamped pitch (0.026834) is below the new 10 deg floor, so the input is raised
  // to (10 deg - 0.026834) * V g (unwinding at the time constant) and adds that times dt.
  fc::Tecs t;
  t.update(level(0, 15), demand(100), kDt);
  auto d = demand(100);
  d.climbout = true;
  d.pitch_min_climbout_rad = 10.0F * kDeg;
  const auto out = t.update(level(0, 15), d, kDt);
  EXPECT_TRUE(t.status().climbout);
  EXPECT_GE(out.throttle_sp, 0.99F);
  const float integ = 1.96133e-4F + (10.0F * kDeg - 0.026834F) * 15.0F * kG * kDt;
  EXPECT_NEAR(t.status().pitch_integ, integ, 1e-4F);
  EXPECT_NEAR(t.status().pitch_sp_unclamped_rad, 10.0F * kDeg + integ / 735.49875F, 1e-5F);
  EXPECT_NEAR(t.status().throttle_integ, 1.0F - out.throttle_sp + 0.1F, 0.1F + 1e-5F);
}

TEST(Tecs, BankAddsThrottle) {
  // 60 deg bank: 1/cos - 1 = 1, so STE_rate_sp += FW_T_RLL2THR = 15 J/kg/s:
  // predicted = 0.6 + 15 / 49.03325 * 0.4 = 0.722366.
  fc::Tecs t;
  auto in = level(100, 15);
  const float phi = 60.0F * kDeg;
  in.r_nb = Eigen::AngleAxisf(phi, Eigen::Vector3f::UnitX()).toRotationMatrix();
  t.update(in, demand(100), kDt);
  EXPECT_NEAR(t.status().throttle_predicted, 0.6F + 15.0F / (5.0F * kG) * 0.4F, 1e-5F);
}

TEST(Tecs, SpeedFilterFollowsAccelerationAndSensor) {
  // Speed derivative: raw = R(2,0) g + a_x, low-passed as PX4: d = 0.95 d_prev + 0.05 raw, from 0.
  // Level with a_x = 1: d = 0.05 on step 1. The filter starts at the sensor (15), error 0, so
  // V = 15 + 0.05 * 0.02 = 15.001. Step 2: d = 0.95 * 0.05 + 0.05 = 0.0975.
  fc::Tecs t;
  auto in = level(100, 15);
  in.accel_x_m_s2 = 1.0F;
  t.update(in, demand(100), kDt);
  EXPECT_NEAR(t.status().speed_derivative_m_s2, 0.05F, 1e-7F);
  EXPECT_NEAR(t.status().tas_state_m_s, 15.001F, 1e-5F);
  t.update(in, demand(100), kDt);
  EXPECT_NEAR(t.status().speed_derivative_m_s2, 0.0975F, 1e-7F);
  // Nose up 10 deg with no specific force along x: raw = -g sin(10 deg), filtered 0.05 of it.
  fc::Tecs t2;
  auto in2 = level(100, 15);
  in2.r_nb = Eigen::AngleAxisf(10.0F * kDeg, Eigen::Vector3f::UnitY()).toRotationMatrix();
  t2.update(in2, demand(100), kDt);
  EXPECT_NEAR(t2.status().speed_derivative_m_s2, -0.05F * kG * std::sin(10.0F * kDeg), 1e-6F);
}

TEST(Tecs, WithoutAirspeedDerivativeIsZeroAndEasIsMidBand) {
  // PX4: speed derivative = 0 when airspeed is not used; EAS = (FW_AIRSPD_MIN + MAX) / 2.
  // Min 10, max 24 -> 17 m/s whatever the (invalid) reading says.
  fc::Tecs t;
  auto in = level(100, 40);
  in.airspeed_valid = false;
  in.accel_x_m_s2 = 3.0F;
  auto d = demand(100);
  d.airspeed_max_m_s = 24.0F;
  t.update(in, d, kDt);
  EXPECT_NEAR(t.status().speed_derivative_m_s2, 0.0F, 0.0F);
  EXPECT_NEAR(t.status().tas_state_m_s, 17.0F, 1e-5F);
}

TEST(Tecs, TasRateIntegratorOnlyRisesBelow3p1) {
  // PX4: while tas_state < 3.1 the TAS-rate integrator input is max(input, 0).
  // Step 1: EAS 2 starts the filter at 2, error 0, then the 3 m/s floor: tas_state = 3.
  // Step 2: EAS 1, error 1 - 3 = -2, input -2 * omega^2 = -8 -> guarded to 0: rate state stays 0
  // (unguarded it would be -8 * 0.02 = -0.16).
  fc::Tecs t;
  t.update(level(100, 2), demand(100), kDt);
  EXPECT_NEAR(t.status().tas_state_m_s, 3.0F, 0.0F);
  t.update(level(100, 1), demand(100), kDt);
  EXPECT_NEAR(t.status().tas_rate_state, 0.0F, 0.0F);
}

TEST(Tecs, HeightDemandIsFirstOrderFilterWithFirstCallRule) {
  // PX4: h = 0.5 (d + h_prev) with h_prev its own last output (not the last input); a previous
  // value within 0.1 m of 0 is the "first call" and becomes the demand. Climb limit raised so the
  // rate limit does not act. Altitude 100, demand 150: h1 = (150 + 100) / 2 = 125, h2 = (150 +
  // 125) / 2 = 137.5 (a true 2-point average of the inputs would give 150).
  fc::TecsConfig c;
  c.climb_rate_max_m_s = 1.0e4F;
  fc::Tecs t(c);
  t.update(level(100, 15), demand(150), kDt);
  EXPECT_NEAR(t.status().hgt_sp_m, 125.0F, 1e-4F);
  t.update(level(100, 15), demand(150), kDt);
  EXPECT_NEAR(t.status().hgt_sp_m, 137.5F, 1e-4F);
  // A non-finite demand holds the previous value.
  t.update(level(100, 15), demand(std::nanf("")), kDt);
  EXPECT_NEAR(t.status().hgt_sp_m, 137.5F, 1e-4F);
  // First call at 0.05 m (|prev| < 0.1): prev := 30, h = (30 + 30) / 2 = 30.
  fc::Tecs t2(c);
  t2.update(level(0.05F, 15), demand(30), kDt);
  EXPECT_NEAR(t2.status().hgt_sp_m, 30.0F, 1e-4F);
}

TEST(Tecs, InitialisationStepZeroesVerticalVelocity) {
  // PX4 _initialize_states sets the vertical velocity state to 0, so on that step
  // STE_rate_err = 0.2 (STE_rate_sp - 0 - 0) = 0 at steady demand; on the next step the measured
  // 2 m/s climb enters: 0.2 (0 - 2 g) + 0.8 * 0 = -0.4 g.
  fc::Tecs t;
  auto in = level(100, 15);
  in.climb_rate_m_s = 2.0F;
  t.update(in, demand(100), kDt);
  EXPECT_NEAR(t.status().ste_rate_error, 0.0F, 1e-6F);
  t.update(in, demand(100), kDt);
  EXPECT_NEAR(t.status().ste_rate_error, -0.4F * kG, 1e-3F);
}

TEST(Tecs, ThrottleSlewMemoryIsTakenBeforeTheIntegrator) {
  // FW_THR_SLEW_MAX 1: at most dt * (1 - 0) * 1 = 0.02 per step, from the slew memory. PX4 stores
  // the memory before the integrator is added: step 1 slews 0.6 -> 0.62 (EAS 12 vs 15 asks for
  // much more), output 0.62 + I1; step 2 slews from 0.62 (not 0.62 + I1) -> 0.64 + I2.
  fc::TecsConfig c;
  c.throttle_slew_per_s = 1.0F;
  fc::Tecs t(c);
  const auto o1 = t.update(level(100, 12), demand(100), kDt);
  const float i1 = t.status().throttle_integ;
  EXPECT_GT(i1, 1.0e-4F);
  EXPECT_NEAR(o1.throttle_sp, 0.62F + i1, 1e-6F);
  const auto o2 = t.update(level(100, 12), demand(100), kDt);
  EXPECT_NEAR(o2.throttle_sp, 0.64F + t.status().throttle_integ, 1e-6F);
}

TEST(Tecs, LongGapIsClampedNotReinitialised) {
  // PX4 clamps dt to 1 s and keeps every state: the pitch integrator continues,
  // I = I_prev + SEB_err * FW_T_INTEG_GAIN * 1 s.
  fc::Tecs t;
  for (int i = 0; i < 50; ++i) t.update(level(100, 15), demand(101), kDt);
  const float before = t.status().pitch_integ;
  EXPECT_GT(before, 0.0F);
  t.update(level(100, 15), demand(101), 5.0F);
  EXPECT_NEAR(t.status().dt_s, 1.0F, 0.0F);
  EXPECT_NEAR(t.status().pitch_integ, before + t.status().seb_error * 0.1F * 1.0F, 1e-5F);
}

TEST(Tecs, DtIsClampedAndCounted) {
  fc::Tecs t;
  t.update(level(100, 15), demand(100), 0.0F);
  EXPECT_NEAR(t.status().dt_s, fc::Tecs::kDtMin, 0.0F);
  EXPECT_EQ(t.status().dt_clamped_count, 1U);
  t.update(level(100, 15), demand(100), 5.0F);
  EXPECT_NEAR(t.status().dt_s, fc::Tecs::kDtMax, 0.0F);
  EXPECT_EQ(t.status().dt_clamped_count, 2U);
  t.update(level(100, 15), demand(100), kDt);
  EXPECT_EQ(t.status().dt_clamped_count, 2U);
}

TEST(Tecs, NotInAirHoldsResetValues) {
  fc::Tecs t;
  auto in = level(0, 0);
  in.in_air = false;
  const auto out = t.update(in, demand(100), kDt);
  EXPECT_NEAR(out.throttle_sp, 0.0F, 0.0F);
  EXPECT_NEAR(out.pitch_sp_rad, 0.0F, 0.0F);
}

// Closed loop on a point-mass energy plant that obeys TECS's own model:
//   pitch follows the demand with a 0.1 s lag, flight-path angle = pitch,
//   total energy rate = (thr - cruise) * 5 g / (1 - cruise) above cruise, * 2 g / cruise below,
//   hdot = V sin(gamma), V Vdot = Edot - g hdot.
struct StepResponse {
  float err_at_10s = 0.0F;  ///< height error 150 - h
  float err_at_20s = 0.0F;
  float final_err = 0.0F;  ///< at 100 s
  float max_h = 0.0F;
  float max_speed_dev = 0.0F;
};

StepResponse altitude_step(const fc::TecsConfig& c) {
  fc::Tecs t(c);
  float h = 100.0F, v = 15.0F, theta = 0.0F, ax = 0.0F;
  const float cruise = 0.6F;
  const auto d = demand(150);
  StepResponse r;
  for (int i = 1; i <= 5000; ++i) {  // 100 s
    fc::TecsInput in = level(h, v);
    const float hdot = v * std::sin(theta);
    in.climb_rate_m_s = hdot;
    in.accel_x_m_s2 = ax;
    in.r_nb = Eigen::AngleAxisf(theta, Eigen::Vector3f::UnitY()).toRotationMatrix();
    const auto out = t.update(in, d, kDt);
    const float thr = out.throttle_sp;
    const float edot = thr >= cruise ? (thr - cruise) * 5.0F * kG / (1.0F - cruise)
                                     : (thr - cruise) * 2.0F * kG / cruise;
    const float vdot = (edot - kG * hdot) / v;
    ax = vdot + kG * std::sin(theta);
    theta += (out.pitch_sp_rad - theta) * kDt / 0.1F;
    h += hdot * kDt;
    v += vdot * kDt;
    r.max_h = std::max(r.max_h, h);
    r.max_speed_dev = std::max(r.max_speed_dev, std::fabs(v - 15.0F));
    if (i == 500) r.err_at_10s = 150.0F - h;
    if (i == 1000) r.err_at_20s = 150.0F - h;
  }
  r.final_err = 150.0F - h;
  return r;
}

// Without integrators, with speed on target (w = 1) and the plant following the demand:
//   V theta_sp = (g e + tau g hdot_sp) / (tau g)  =>  hdot = hdot_sp + e / tau,
//   hdot_sp = 0.05 e + 0.8 hdot_adj  =>  de/dt = 0.2 hdot_adj - (0.05 + 1/5) e = 0.2 hdot_adj -
//   0.25 e.
// The setpoint ramps at FW_T_CLMB_MAX = 5 m/s for 10 s: e -> 4 (1 - exp(-t/4)) = 3.67 m at 10 s
// behind h_adj, which itself lags the ramp by the 0.1/0.9 low-pass (tau = -dt/ln 0.9 = 0.19 s, so
// 5 * 0.19 = 0.95 m): 150 - h = 4.62 m at 10 s. Then a first-order decay with tau = 4 s:
// 4.62 exp(-10/4) = 0.38 m at 20 s; no overshoot.
TEST(Tecs, ClosedLoopAltitudeStepIsFirstOrderAsPredicted) {
  fc::TecsConfig c;
  c.integrator_gain = 0.0F;
  const StepResponse r = altitude_step(c);
  EXPECT_NEAR(r.err_at_10s, 4.62F, 0.3F);
  EXPECT_NEAR(r.err_at_20s, 0.38F, 0.15F);
  EXPECT_LT(std::fabs(r.final_err), 0.05F);
  EXPECT_LT(r.max_h, 150.3F);
  EXPECT_LT(r.max_speed_dev, 1.0F);
}

// With the v1.10 integrators the SEB integrator also acts on the ramp lag, so the lag at 10 s can
// only be smaller than the 4.62 m above; it removes the residual at the cost of a small overshoot.
// Bound: settles within 0.2 m by 100 s, overshoot < 2 m.
TEST(Tecs, ClosedLoopAltitudeStepWithDefaultsSettles) {
  const StepResponse r = altitude_step(fc::TecsConfig{});
  EXPECT_GT(r.err_at_10s, 2.0F);
  EXPECT_LT(r.err_at_10s, 4.62F + 0.3F);
  EXPECT_LT(std::fabs(r.final_err), 0.2F);
  EXPECT_LT(r.max_h, 152.0F);
  EXPECT_LT(r.max_speed_dev, 1.5F);
}

}  // namespace
