// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <cstdint>

namespace fc {

/// TECS gains and limits, SI units (PX4 v1.10 defaults).
struct TecsConfig {
  float climb_rate_max_m_s = 5.0F;     ///< FW_T_CLMB_MAX
  float sink_rate_min_m_s = 2.0F;      ///< FW_T_SINK_MIN (sink at minimum throttle)
  float sink_rate_max_m_s = 5.0F;      ///< FW_T_SINK_MAX
  float time_const_s = 5.0F;           ///< FW_T_TIME_CONST (pitch loop)
  float throttle_time_const_s = 8.0F;  ///< FW_T_THRO_CONST
  float throttle_damping = 0.5F;       ///< FW_T_THR_DAMP
  float integrator_gain = 0.1F;        ///< FW_T_INTEG_GAIN
  float vert_accel_limit_m_s2 = 7.0F;  ///< FW_T_VERT_ACC
  float speed_omega_rad_s = 2.0F;      ///< FW_T_SPD_OMEGA (airspeed complementary filter)
  float roll_to_throttle = 15.0F;      ///< FW_T_RLL2THR, (J/kg/s) per unit of (1/cos(roll) - 1)
  float speed_weight = 1.0F;           ///< FW_T_SPDWEIGHT: 0 height only .. 2 speed only
  float pitch_damping = 0.0F;          ///< FW_T_PTCH_DAMP
  float height_rate_p = 0.05F;         ///< FW_T_HRATE_P, 1/s
  float height_rate_ff = 0.8F;         ///< FW_T_HRATE_FF
  float speed_rate_p = 0.02F;          ///< FW_T_SRATE_P, 1/s
  float throttle_slew_per_s = 0.0F;    ///< FW_THR_SLEW_MAX, full range per s; 0 = off
};

/// What TECS measures, one sample.
struct TecsInput {
  float altitude_m = 0.0F;        ///< above home, m (= -pos_ned.z)
  float climb_rate_m_s = 0.0F;    ///< up, m/s (= -vel_ned.z)
  float airspeed_eas_m_s = 0.0F;  ///< equivalent (indicated) airspeed, m/s
  float eas_to_tas = 1.0F;        ///< TAS / EAS
  bool airspeed_valid = false;    ///< false: no airspeed (EAS = (min + max) / 2, throttle FF only)
  float accel_x_m_s2 = 0.0F;      ///< body x specific force, m/s^2, FRD
  Eigen::Matrix3f r_nb = Eigen::Matrix3f::Identity();  ///< attitude, body FRD -> NED
  float pitch_rad = 0.0F;  ///< current pitch, used to initialise the pitch slew
  bool in_air = false;     ///< false: states reset, outputs stay at their reset values
};

/// What TECS is asked for, one sample (PX4's tecs_update_pitch_throttle arguments).
struct TecsDemand {
  float altitude_sp_m = 0.0F;          ///< above home, m
  float airspeed_sp_m_s = 15.0F;       ///< EAS setpoint, m/s
  float airspeed_min_m_s = 10.0F;      ///< FW_AIRSPD_MIN (EAS)
  float airspeed_max_m_s = 20.0F;      ///< FW_AIRSPD_MAX (EAS)
  float pitch_min_rad = -0.78539816F;  ///< FW_P_LIM_MIN
  float pitch_max_rad = 0.78539816F;   ///< FW_P_LIM_MAX
  float throttle_min = 0.0F;           ///< FW_THR_MIN
  float throttle_max = 1.0F;           ///< FW_THR_MAX
  float throttle_cruise = 0.6F;        ///< FW_THR_CRUISE
  bool climbout = false;               ///< take-off climb: max throttle, pitch >= climbout min
  float pitch_min_climbout_rad = 0.17453292F;  ///< lower pitch limit in climbout
};

/// TECS internals for logging and tests.
struct TecsStatus {
  float hgt_sp_m = 0.0F;      ///< after the first-order demand filter and rate limit
  float hgt_sp_adj_m = 0.0F;  ///< after the low-pass
  float hgt_rate_sp_m_s = 0.0F;
  float tas_state_m_s = 0.0F;          ///< complementary-filtered TAS
  float tas_rate_state = 0.0F;         ///< filter's integrator, m/s^2
  float speed_derivative_m_s2 = 0.0F;  ///< low-passed dV/dt, 0 without airspeed
  float tas_sp_adj_m_s = 0.0F;
  float tas_rate_sp_m_s2 = 0.0F;
  float ste_error = 0.0F;       ///< J/kg
  float ste_rate_error = 0.0F;  ///< J/kg/s (filtered)
  float ste_rate_sp = 0.0F;     ///< J/kg/s, within the climb/sink limits
  float seb_error = 0.0F;       ///< J/kg
  float seb_rate_error = 0.0F;  ///< J/kg/s
  float throttle_integ = 0.0F;
  float pitch_integ = 0.0F;  ///< J/kg
  float throttle_predicted = 0.0F;
  float pitch_sp_unclamped_rad = 0.0F;
  float spe_weight = 1.0F;
  float ske_weight = 1.0F;
  float dt_s = 0.0F;  ///< dt after clamping to [0.001, 1]
  bool underspeed = false;
  bool uncommanded_descent = false;
  bool climbout = false;
  std::uint32_t dt_clamped_count = 0;  ///< updates whose dt was outside [0.001, 1] s
};

/// TECS output: the longitudinal attitude setpoint.
struct TecsOutput {
  float pitch_sp_rad = 0.0F;
  float throttle_sp = 0.0F;  ///< [throttle_min, throttle_max]
};

/// PX4 v1.10 (ECL) Total Energy Control System: height and airspeed -> pitch and throttle, with
/// underspeed protection, uncommanded-descent recovery and take-off climbout.
class Tecs {
 public:
  static constexpr float kDtMin = 0.001F;  ///< s
  static constexpr float kDtMax = 1.0F;    ///< s; a larger gap is flown as one kDtMax step

  explicit Tecs(const TecsConfig& config = {});
  void configure(const TecsConfig& config);

  /// Forces a state re-initialisation on the next update (as after landing).
  void reset();

  /// One step. dt_s is clamped to [kDtMin, kDtMax] (counted in status().dt_clamped_count).
  TecsOutput update(const TecsInput& in, const TecsDemand& demand, float dt_s);

  const TecsOutput& output() const { return out_; }
  const TecsStatus& status() const { return st_; }
  const TecsConfig& config() const { return config_; }

 private:
  // The steps of update(), each called once from it: inline there, so that the 50 Hz update
  // pays no call, no argument set-up and no reload of the members across a call for them
  // (firmware/budget/README.md, thirteenth round).
  [[gnu::always_inline]] inline void initialise_states(const TecsInput& in, const TecsDemand& d,
                                                       float eas);
  [[gnu::always_inline]] inline void update_speed(const TecsDemand& d, float eas);
  [[gnu::always_inline]] inline void update_height(float altitude_sp_m);
  [[gnu::always_inline]] inline void update_throttle(const TecsInput& in, float cruise);
  [[gnu::always_inline]] inline void update_pitch();

  TecsConfig config_;
  TecsOutput out_;
  TecsStatus st_;

  bool initialised_ = false;
  bool airspeed_enabled_ = false;
  float dt_ = 0.02F;
  float eas2tas_ = 1.0F;
  // measured
  float vert_pos_ = 0.0F;  ///< m, up
  float vert_vel_ = 0.0F;  ///< m/s, up
  // setpoints and their filter memories
  float hgt_sp_in_prev_ = 0.0F;
  float hgt_sp_prev_ = 0.0F;
  float hgt_sp_adj_prev_ = 0.0F;
  float tas_sp_ = 0.0F;
  float tas_min_ = 0.0F;
  float tas_max_ = 0.0F;
  // from the configuration (configure())
  float ste_rate_max_ = 0.0F;     ///< J/kg/s: climb at max throttle (FW_T_CLMB_MAX g)
  float ste_rate_min_ = 0.0F;     ///< J/kg/s: sink at min throttle (-FW_T_SINK_MIN g)
  float ste_to_throttle_ = 0.0F;  ///< 1 / (FW_T_THRO_CONST (ste_rate_max - ste_rate_min))
  float speed_weight_ = 1.0F;     ///< FW_T_SPDWEIGHT within [0, 2]
  bool throttle_slew_ = false;    ///< |FW_THR_SLEW_MAX| > 0.01: the throttle slew limit is on
  // limits of this step
  float throttle_min_ = 0.0F;
  float throttle_max_ = 1.0F;
  float pitch_min_ = 0.0F;
  float pitch_max_ = 0.0F;
  float last_throttle_ = 0.0F;  ///< slew memory: throttle before the integrator (PX4)
  float last_pitch_ = 0.0F;
  // energies, J/kg and J/kg/s
  float spe_sp_ = 0.0F, ske_sp_ = 0.0F, spe_rate_sp_ = 0.0F, ske_rate_sp_ = 0.0F;
  float spe_ = 0.0F, ske_ = 0.0F, spe_rate_ = 0.0F, ske_rate_ = 0.0F;
};

}  // namespace fc
