// SPDX-License-Identifier: MIT
#include "sim/sitl/sitl_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/app/param_table.hpp"
#include "shared/control/mixer_params.hpp"
#include "sim/sitl/basic_autopilot.hpp"
#include "sim/sitl/missions.hpp"

namespace {

/// The tests' autopilots (a recorder, a sweep, the reference autopilot) take the state and have
/// no estimator: they fly on the true state.
sim::sitl::Scenario on_truth() {
  sim::sitl::Scenario sc;
  sc.state_source = sim::sitl::StateSource::Truth;
  return sc;
}

/// Records what the runner hands the flight application; surfaces neutral, the motor at
/// `throttle` (off unless a test sets it).
class Recorder final : public sim::sitl::Autopilot {
 public:
  fc::ActuatorCommands tick(std::uint64_t now_us, const fc::VehicleState& s,
                            const hal::RcFrame& rc) override {
    times.push_back(now_us);
    state_times.push_back(s.time_us);
    ch8.push_back(rc.pulse_us[7]);
    ch6.push_back(rc.pulse_us[5]);
    accel_x.push_back(s.accel_b.x());
    north_m.push_back(s.pos_ned.x());
    fc::ActuatorCommands cmd{};
    cmd[fc::Actuator::Thr] = throttle;
    return cmd;
  }
  sim::sitl::AutopilotStatus status() const override { return {}; }
  float throttle = 0.0F;
  std::vector<std::uint64_t> times, state_times;
  std::vector<std::uint16_t> ch8;
  std::vector<std::uint16_t> ch6;
  std::vector<float> accel_x;
  std::vector<float> north_m;
};

TEST(SitlRunner, ControlTicksEveryFourPhysicsStepsOnTheSimClock) {
  Recorder r;
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 0.1;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  const auto s = run.run();
  ASSERT_EQ(r.times.size(), 25U);  // 0.1 s at 250 Hz
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    EXPECT_EQ(r.times[i], 4000U * i);
    EXPECT_EQ(r.state_times[i], r.times[i]) << "the state is valid at the tick time";
  }
  EXPECT_EQ(s.physics_steps, 100U);
  EXPECT_EQ(run.now_us(), 100'000U);
  EXPECT_EQ(s.end, sim::sitl::FlightEnd::DurationElapsed);
}

TEST(SitlRunner, PhysicsRateAndDividerAreConfigurable) {
  Recorder r;
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 0.1;
  sc.physics_rate_hz = 2000;
  sc.control_divider = 10;  // 200 Hz control
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  const auto s = run.run();
  EXPECT_EQ(s.physics_steps, 200U);
  EXPECT_EQ(r.times.size(), 20U);
  EXPECT_EQ(r.times[1], 5000U);
}

TEST(SitlRunner, FailureSwitchDrivesRcChannel8) {
  Recorder r;
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 0.2;
  sc.failure_switch = {{40'000, 80'000}};
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  run.run();
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    const bool on = r.times[i] >= 40'000 && r.times[i] < 80'000;
    EXPECT_EQ(r.ch8[i], on ? 2000 : 1000) << r.times[i];
  }
}

TEST(SitlRunner, FailureSwitchOnTheScenarioChannel) {
  Recorder r;
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 0.1;
  sc.failure_switch = {{40'000, 80'000}};
  sc.failure_switch_channel = 6;  // FW_AF_RC_CHAN = 6
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  run.run();
  ASSERT_FALSE(r.ch6.empty());
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    const bool on = r.times[i] >= 40'000 && r.times[i] < 80'000;
    EXPECT_EQ(r.ch6[i], on ? 2000 : 1000) << r.times[i];
    EXPECT_EQ(r.ch8[i], 1500) << "channel 8 is not the switch";
  }
}

TEST(SitlRunner, CatapultIsSeenOnTheBodyXAccelerometer) {
  Recorder r;
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 2.0;
  sc.launch_time_s = 1.0;
  sc.catapult_accel_m_s2 = 40.0;
  sc.catapult_duration_s = 0.3;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  run.run();
  float before = 0.0F, during = 0.0F;
  for (std::size_t i = 0; i < r.times.size(); ++i) {
    if (r.times[i] > 100'000 && r.times[i] < 1'000'000) before = std::max(before, r.accel_x[i]);
    if (r.times[i] > 1'050'000 && r.times[i] < 1'250'000) during = std::max(during, r.accel_x[i]);
  }
  EXPECT_LT(before, 1.0F);
  // 40 m/s^2 of push, less ground friction (mu 0.1 * g) and a little drag.
  EXPECT_GT(during, 35.0F);
}

TEST(SitlRunner, TheLauncherHoldsTheAirframeAtIdleThrustUntilTheCatapultFires) {
  // PX4 runs the motor at FW_THR_IDLE (0.15) before it detects the launch; standing free on its
  // skid the default airframe would roll forward at about 0.5 m/s² under it.
  Recorder r;
  r.throttle = 0.15F;
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 1.5;
  sc.launch_time_s = 1.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
  run.run();
  ASSERT_FALSE(r.times.empty());
  for (std::size_t i = 0; i < r.times.size() && r.times[i] <= 1'000'000; ++i) {
    ASSERT_LT(std::abs(r.north_m[i] - r.north_m[0]), 1e-4F) << "held at " << r.times[i] << " us";
    ASSERT_LT(std::abs(r.accel_x[i]), 1e-2F) << "the IMU reads rest at " << r.times[i] << " us";
  }
  EXPECT_GT(r.north_m.back() - r.north_m[0], 2.0F) << "released, the catapult pushes it away";
}

TEST(SitlRunner, BadScenarioIsRejectedByName) {
  Recorder r;
  sim::sitl::Scenario sc = on_truth();
  sc.physics_rate_hz = 999;
  try {
    sim::sitl::SitlRunner run(sc, sim::default_airframe(), r, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("physics_rate_hz"), std::string::npos) << e.what();
  }
  sc = on_truth();
  sc.turbulence_w20_m_s = -1.0;
  EXPECT_THROW(sim::sitl::SitlRunner(sc, sim::default_airframe(), r, {}), std::invalid_argument);
}

/// An autopilot with an estimator: counts which tick the runner calls.
class SensorCounter final : public sim::sitl::SensorAutopilot {
 public:
  fc::ActuatorCommands tick(std::uint64_t, const fc::VehicleState&, const hal::RcFrame&) override {
    ++state_ticks;
    return {};
  }
  fc::ActuatorCommands tick(std::uint64_t, fw::SensorInput&, const hal::RcFrame&) override {
    ++sensor_ticks;
    return {};
  }
  sim::sitl::AutopilotStatus status() const override { return {}; }
  int state_ticks = 0;
  int sensor_ticks = 0;
};

TEST(SitlRunner, EstimateFliesOnlyASensorAutopilotOnItsSensorTick) {
  sim::sitl::Scenario sc;
  sc.duration_s = 0.1;
  sc.state_source = sim::sitl::StateSource::Estimate;
  Recorder truth_only;
  try {
    sim::sitl::SitlRunner run(sc, sim::default_airframe(), truth_only, {});
    FAIL() << "a truth-only autopilot was given an estimate scenario";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("state_source estimate"), std::string::npos) << e.what();
  }
  SensorCounter estimating;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), estimating, {});
  run.run();
  EXPECT_EQ(estimating.sensor_ticks, 25);  // 0.1 s at 250 Hz
  EXPECT_EQ(estimating.state_ticks, 0);
  sc.state_source = sim::sitl::StateSource::Truth;
  SensorCounter truth_fed;
  sim::sitl::SitlRunner truth_run(sc, sim::default_airframe(), truth_fed, {});
  truth_run.run();
  EXPECT_EQ(truth_fed.state_ticks, 25);
  EXPECT_EQ(truth_fed.sensor_ticks, 0);
}

std::string refusal(const sim::sitl::Scenario& sc, sim::sitl::Autopilot& ap) {
  try {
    sim::sitl::SitlRunner run(sc, sim::default_airframe(), ap, {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(SitlRunner, DefaultsAreTheEstimateAndTheBoardsPwmStage) {
  const sim::sitl::Scenario sc;
  EXPECT_EQ(sc.state_source, sim::sitl::StateSource::Estimate);
  ASSERT_TRUE(sc.servo_pwm.has_value());
  // The parameter table's PWM_AUX_* defaults: AUX1..5 = AIL_L, AIL_R, ELE, THR, RUD, 1000..2000
  // us, disarmed surfaces centred and the motor at PWM_MOTOR_OFF, no trims, no reversals.
  const fc::ParamStore params{fw::kParamTable};
  const fc::MixerParamsResult defaults = fc::mixer_config(params);
  ASSERT_EQ(defaults.error, fc::MixerConfigError::None);
  const fc::PwmConfig& p = *sc.servo_pwm;
  EXPECT_EQ(p.actuator_on_aux, defaults.pwm.actuator_on_aux);
  EXPECT_EQ(p.actuator_on_aux,
            (std::array<std::uint8_t, fc::kAuxChannels>{0, 1, 2, 3, 4, fc::kActuatorCount,
                                                        fc::kActuatorCount, fc::kActuatorCount}));
  EXPECT_EQ(p.min_us, 1000);
  EXPECT_EQ(p.max_us, 2000);
  EXPECT_EQ(p.disarmed_us, defaults.pwm.disarmed_us);
  EXPECT_EQ(p.disarmed_us[3], fc::kPwmMotorOffUs);
  EXPECT_EQ(p.reverse_mask, 0);
  EXPECT_EQ(p.trim, defaults.pwm.trim);

  // The default flies on the sensor samples.
  SensorCounter ap;
  sim::sitl::Scenario short_flight;
  short_flight.duration_s = 0.1;
  sim::sitl::SitlRunner run(short_flight, sim::default_airframe(), ap, {});
  run.run();
  EXPECT_EQ(ap.sensor_ticks, 25);
  EXPECT_EQ(ap.state_ticks, 0);
}

TEST(SitlRunner, EstimateWithoutEstimatorOrGroundAlignmentIsRefusedByName) {
  Recorder r;
  EXPECT_NE(refusal(sim::sitl::Scenario{}, r).find("needs an autopilot with an onboard estimator"),
            std::string::npos)
      << refusal(sim::sitl::Scenario{}, r);
  SensorCounter ap;
  sim::sitl::Scenario in_air;
  in_air.launch = sim::sitl::LaunchMode::InAir;
  EXPECT_NE(refusal(in_air, ap)
                .find("needs the catapult launch (the estimator aligns on the "
                      "ground)"),
            std::string::npos)
      << refusal(in_air, ap);
  in_air.state_source = sim::sitl::StateSource::Truth;
  EXPECT_EQ(refusal(in_air, ap), "");
  EXPECT_EQ(refusal(on_truth(), r), "");
}

TEST(SitlRunner, ReferenceAutopilotFliesTheRectangle) {
  const auto mission = sim::sitl::rectangle_mission();
  sim::sitl::BasicAutopilot ap(mission);
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 200.0;
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), ap, mission);
  const auto s = run.run();
  EXPECT_EQ(s.end, sim::sitl::FlightEnd::MissionFinished);
  EXPECT_LT(s.max_cross_track_m, 60.0);
}

/// A sweep of commands over the surfaces' and the throttle's range, one per tick; `safe_from`:
/// from this tick on the status asks for safe outputs.
class Sweep final : public sim::sitl::Autopilot {
 public:
  explicit Sweep(std::size_t safe_from = ~std::size_t{0}) : safe_from_(safe_from) {}
  fc::ActuatorCommands tick(std::uint64_t, const fc::VehicleState&, const hal::RcFrame&) override {
    const float x = static_cast<float>(ticks_ % 201) / 100.0F - 1.0F;  // -1 .. 1 in 0.01 steps
    fc::ActuatorCommands c;
    c.value = {x, -x, 0.5F * x, 0.5F * (x + 1.0F), 0.37F * x};
    ++ticks_;
    given.push_back(c);
    return c;
  }
  sim::sitl::AutopilotStatus status() const override {
    sim::sitl::AutopilotStatus st;
    st.outputs_safe = ticks_ > safe_from_;
    return st;
  }
  std::vector<fc::ActuatorCommands> given;

 private:
  std::size_t ticks_ = 0;
  std::size_t safe_from_;
};

/// The servos' positions over a run, one per tick (what the physics flew).
std::vector<fc::ActuatorCommands> fly_sweep(Sweep& ap, const sim::sitl::Scenario& sc) {
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), ap, {});
  std::vector<fc::ActuatorCommands> servo;
  while (run.step()) servo.push_back(run.commands());
  servo.push_back(run.commands());
  return servo;
}

TEST(SitlRunner, ServoPwmPathIsTheCommandsToTheMicrosecond) {
  // The board's PWM stage (default PWM_AUX_*: AUX1..5 = the actuators, 1000..2000 us) read back
  // by the servo rail: each servo is where the command puts it, to the 1 us step (surfaces 2/1000
  // of their travel per us, throttle 1/1000).
  Sweep ap;
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 0.5;
  sc.servo_pwm = fc::PwmConfig{};
  const std::vector<fc::ActuatorCommands> servo = fly_sweep(ap, sc);
  ASSERT_EQ(servo.size(), ap.given.size());
  ASSERT_GE(servo.size(), 125U);
  for (std::size_t i = 0; i < servo.size(); ++i) {
    for (std::size_t a = 0; a < fc::kActuatorCount; ++a) {
      const float step = a == fc::index_of(fc::Actuator::Thr) ? 1e-3F : 2e-3F;
      ASSERT_NEAR(servo[i].value[a], ap.given[i].value[a], 0.5F * step + 1e-6F)
          << "tick " << i << " actuator " << a;
    }
  }
  // Without the PWM stage the servos take the commands unquantised.
  Sweep direct;
  sc.servo_pwm.reset();
  const std::vector<fc::ActuatorCommands> exact = fly_sweep(direct, sc);
  for (std::size_t i = 0; i < exact.size(); ++i) EXPECT_EQ(exact[i].value, direct.given[i].value);
}

TEST(SitlRunner, ServoPwmPathAppliesTrimsReversalsAndDisarmedPulses) {
  Sweep ap(/*safe_from=*/50);
  sim::sitl::Scenario sc = on_truth();
  sc.duration_s = 0.4;
  fc::PwmConfig pwm;
  pwm.trim[0] = 0.1F;          // AUX1, AIL_L: +0.1
  pwm.reverse_mask = 1U << 2;  // AUX3, ELE: reversed
  sc.servo_pwm = pwm;
  const std::vector<fc::ActuatorCommands> servo = fly_sweep(ap, sc);
  ASSERT_EQ(servo.size(), ap.given.size());
  ASSERT_EQ(servo.size(), 100U);  // 0.4 s at 250 Hz
  for (std::size_t i = 0; i < 50; ++i) {
    const auto& c = ap.given[i].value;
    EXPECT_NEAR(servo[i].value[0], std::clamp(c[0] + 0.1F, -1.0F, 1.0F), 1.1e-3F) << i;
    EXPECT_NEAR(servo[i].value[2], -c[2], 1.1e-3F) << i;
  }
  // Safe outputs: every channel at its disarmed pulse (surfaces centred, motor off).
  for (std::size_t i = 50; i < servo.size(); ++i) {
    EXPECT_EQ(servo[i].value, (std::array<float, fc::kActuatorCount>{0.0F, 0.0F, 0.0F, 0.0F, 0.0F}))
        << i;
  }
}

}  // namespace
