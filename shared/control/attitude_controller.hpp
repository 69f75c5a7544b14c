// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <cstdint>

#include "shared/control/angle_channel.hpp"
#include "shared/control/attitude_config.hpp"
#include "shared/control/euler.hpp"
#include "shared/control/yaw_controller.hpp"
#include "shared/core/angle_augmentation.hpp"
#include "shared/core/control_demand.hpp"
#include "shared/core/vehicle_state.hpp"

namespace fc {

/// What the attitude loops measure.
struct AttitudeMeasurement {
  float roll_rad = 0.0F;
  float pitch_rad = 0.0F;
  Eigen::Vector3f rates_b = Eigen::Vector3f::Zero();  ///< body rate, rad/s, FRD
  float airspeed_ias_mps = 0.0F;                      ///< indicated airspeed, m/s
  bool airspeed_valid = false;
  bool landed = false;  ///< integrators are held at zero on the ground
};

/// Euler angles, body rates, IAS and landed flag of a vehicle state.
AttitudeMeasurement attitude_measurement(const VehicleState& state);
/// The same with the attitude already converted (once per tick, shared with position control).
AttitudeMeasurement attitude_measurement(const VehicleState& state, const AttitudeSolution& att);

/// vehicle_attitude_setpoint as PX4's position controller publishes it (yaw is not used: the
/// wheel controller is omitted, the paper's airframe is hand/catapult launched).
struct AttitudeSetpoint {
  float roll_rad = 0.0F;
  float pitch_rad = 0.0F;
  float throttle = 0.0F;             ///< [0, 1], passed through
  bool reset_integrals = false;      ///< roll/pitch/yaw_reset_integral
  bool rate_control_enabled = true;  ///< false locks the integrators (flag_control_rates_enabled)
  bool reset_roll_integral = false;  ///< roll_reset_integral alone (left a loiter circle)
};

struct AngleLoopOutput {
  Eigen::Vector3f euler_rate_sp =
      Eigen::Vector3f::Zero();                             ///< (phi_dot, theta_dot, psi_dot), rad/s
  Eigen::Vector3f body_rate_sp = Eigen::Vector3f::Zero();  ///< (p, q, r), rad/s FRD, limited
  float roll_error_rad = 0.0F;                             ///< phi_sp - phi
  float pitch_error_rad = 0.0F;                            ///< theta_sp - theta
  AirspeedScaling airspeed{};
};

struct RateLoopOutput {
  ControlDemand pid{};  ///< rate-loop outputs in [-1, 1], throttle from the setpoint; no trims
  Eigen::Vector3f rate_error = Eigen::Vector3f::Zero();  ///< body_rate_sp - rates_b, rad/s FRD
  Eigen::Vector3f integrator = Eigen::Vector3f::Zero();  ///< roll, pitch, yaw integrators
  AirspeedScaling airspeed{};
};

/// Run-time faults of the attitude controller (counted, for the log).
struct AttitudeFaultCounts {
  std::uint32_t nonfinite_inputs = 0;  ///< rate-loop calls rejected for non-finite inputs
  std::uint32_t nonfinite_outputs =
      0;  ///< non-finite rate-loop or final outputs (integrator reset)
};

/// PX4 v1.10 fixed-wing attitude control (fw_att_control + ECL attitude_fw) in three stages:
///   1. angle_step(): roll/pitch angle P loops, coordinated-turn yaw rate, Euler -> body rates,
///      body-rate limits;
///   2. rate_step(): roll/pitch/yaw rate PI + FF with airspeed scaling (integrators reset when
///      landed or on request, locked when rate control is off or dt > 0.5 s, reset on NaN);
///   3. finalize(): trims and FW_RLL_TO_YAW_FF on the (possibly RCAC-mixed) demand.
/// With RCAC the application adds u_theta/u_phi in stage 1 (or to body_rate_sp) and computes
/// alpha * pid + u_omega between stages 2 and 3. update() is stages 1-3 without augmentation.
class AttitudeController {
 public:
  AttitudeController() { configure(AttitudeConfig{}); }
  explicit AttitudeController(const AttitudeConfig& c) { configure(c); }

  /// New parameters; integrators and previous setpoints are kept (PX4 parameter update).
  void configure(const AttitudeConfig& c);
  const AttitudeConfig& config() const { return config_; }

  AngleLoopOutput angle_step(const AttitudeSetpoint& sp, const AttitudeMeasurement& m,
                             const AngleAugmentation& aug = {});

  /// body_rate_sp: rad/s FRD (from angle_step, optionally augmented). dt_s: time since last call.
  RateLoopOutput rate_step(const Eigen::Vector3f& body_rate_sp, const AttitudeSetpoint& sp,
                           const AttitudeMeasurement& m, float dt_s);
  /// The same with the airspeed scaling of this tick's angle_step (computed once per tick).
  RateLoopOutput rate_step(const Eigen::Vector3f& body_rate_sp, const AttitudeSetpoint& sp,
                           const AttitudeMeasurement& m, const AirspeedScaling& airspeed,
                           float dt_s);

  /// Adds trims (airspeed-interpolated) and the roll-to-yaw feed-forward; a non-finite axis becomes
  /// its trim alone (counted). Roll/pitch/yaw of `u` in [-1, 1]; airspeed from the angle stage.
  ControlDemand finalize(const ControlDemand& u, const AirspeedScaling& airspeed);

  /// angle_step + rate_step + finalize.
  ControlDemand update(const AttitudeSetpoint& sp, const AttitudeMeasurement& m, float dt_s);

  void reset_integrators();
  AttitudeFaultCounts faults() const;

  const AngleChannel& roll() const { return roll_; }
  const AngleChannel& pitch() const { return pitch_; }
  const YawController& yaw() const { return yaw_; }

 private:
  AttitudeConfig config_{};
  AngleChannel roll_{};
  AngleChannel pitch_{};
  YawController yaw_{};
  std::uint32_t nonfinite_final_ = 0;
};

}  // namespace fc
