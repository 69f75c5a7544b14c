// SPDX-License-Identifier: MIT
// The control core on the target, against values derived by hand from the PX4 v1.10 laws
// (PX4 v1.10's parameter defaults) and the project's mixer/PWM conventions.
#include "firmware/boards/common/self_test.hpp"
#include "shared/control/attitude_controller.hpp"
#include "shared/control/mixer.hpp"
#include "shared/control/pwm_mapper.hpp"

FW_SELF_TEST(attitude_angle_loops_by_hand) {
  fc::AttitudeController attitude;  // defaults: FW_R_TC = FW_P_TC = 0.4 s
  fc::AttitudeMeasurement m{};
  m.airspeed_ias_mps = 15.0F;
  m.airspeed_valid = true;
  fc::AttitudeSetpoint sp{};
  volatile float roll_sp = 0.2F;  // volatile: computed on the target, not folded at compile time
  volatile float pitch_sp = 0.1F;
  sp.roll_rad = roll_sp;
  sp.pitch_rad = pitch_sp;
  const fc::AngleLoopOutput out = attitude.angle_step(sp, m);
  // ECL roll/pitch: rate setpoint = angle error / time constant.
  t.check_near(out.roll_error_rad, 0.2F, 1e-6F, "roll error = 0.2 - 0");
  t.check_near(out.pitch_error_rad, 0.1F, 1e-6F, "pitch error = 0.1 - 0");
  t.check_near(out.euler_rate_sp.x(), 0.2F / 0.4F, 1e-5F,
               "roll rate sp = 0.2 rad / 0.4 s = 0.5 rad/s");
  t.check_near(out.euler_rate_sp.y(), 0.1F / 0.4F, 1e-5F,
               "pitch rate sp = 0.1 rad / 0.4 s = 0.25 rad/s");
}

FW_SELF_TEST(level_flight_gives_neutral_surfaces) {
  // Zero errors, zero rates, zero trims: every rate-loop output is zero; throttle passes through.
  fc::AttitudeController attitude;
  fc::AttitudeMeasurement m{};
  m.airspeed_ias_mps = 15.0F;
  m.airspeed_valid = true;
  fc::AttitudeSetpoint sp{};
  sp.throttle = 0.6F;
  const fc::ControlDemand d = attitude.update(sp, m, 0.004F);
  t.check_near(d.roll, 0.0F, 1e-6F, "roll demand 0");
  t.check_near(d.pitch, 0.0F, 1e-6F, "pitch demand 0");
  t.check_near(d.yaw, 0.0F, 1e-6F, "yaw demand 0");
  t.check_near(d.throttle, 0.6F, 1e-6F, "throttle passed through");
}

FW_SELF_TEST(mixer_and_pwm_by_hand) {
  fc::Mixer mixer;  // default: identity of the sign convention, limits [-1, 1] / [0, 1]
  volatile float roll = 0.3F;
  const fc::ActuatorCommands c = mixer.mix({roll, -0.2F, 0.1F, 0.7F});
  t.check_near(c[fc::Actuator::AilL], 0.3F, 1e-6F, "AIL_L = +roll");
  t.check_near(c[fc::Actuator::AilR], 0.3F, 1e-6F, "AIL_R = +roll");
  t.check_near(c[fc::Actuator::Ele], -0.2F, 1e-6F, "ELE = pitch");
  t.check_near(c[fc::Actuator::Thr], 0.7F, 1e-6F, "THR = throttle");
  fc::PwmMapper mapper;  // PWM_AUX_MIN 1000, PWM_AUX_MAX 2000, AUX1..5 = AIL_L AIL_R ELE THR RUD
  const fc::PwmFrame f = mapper.map(c, /*armed=*/true);
  // Surfaces: 1500 + 500 * u -> 0.3 -> 1650, -0.2 -> 1400; throttle: 1000 + 1000 * 0.7 = 1700.
  t.check(f.pulse_us[0] >= 1649 && f.pulse_us[0] <= 1651, "AUX1 AIL_L 0.3 -> 1650 us");
  t.check(f.pulse_us[2] >= 1399 && f.pulse_us[2] <= 1401, "AUX3 ELE -0.2 -> 1400 us");
  t.check(f.pulse_us[3] >= 1699 && f.pulse_us[3] <= 1701, "AUX4 THR 0.7 -> 1700 us");
  const fc::PwmFrame off = mapper.map(c, /*armed=*/false);
  t.check(off.pulse_us[3] == fc::kPwmMotorOffUs && off.pulse_us[0] == 1500,
          "disarmed: motor off, surfaces 1500 us");
}
