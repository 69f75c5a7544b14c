// SPDX-License-Identifier: MIT
// Closed loop, the firmware's flight application on the ODE airframe at cruise: the physical
// failure effects must disturb the flight. A hard-over aileron makes a roll disturbance the
// controller has to fight; a floating elevator (neutral) changes the pitch trim.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "scenario_fixture.hpp"
#include "shared/failure/failure_timeline_entry.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::uint64_t kSwitchOnUs = 40'000'000;  // after 30 s of settling at cruise
constexpr std::uint64_t kFailUs = kSwitchOnUs + 1'000'000;
/// The aileron is released 1.5 s after the onset: about the chain's mean dwell at the defaults,
/// 1 / (1 - 0.3) s. (Held for 10 s, a hard-over aileron rolls this airframe past 120 degrees and
/// it crashes.) The elevator floats for 10 s, long enough for the new trim to show.
constexpr std::uint64_t kAileronHeldUs = 1'500'000;
constexpr std::uint64_t kElevatorHeldUs = 10'000'000;

struct Window {
  double max_bank_err_rad = 0.0;  ///< max |roll - roll setpoint| while failed
  double signed_peak_rad = 0.0;   ///< the bank error of largest magnitude, with its sign
  double max_alt_err_m = 0.0;     ///< max |alt - 50 m| while failed
  double ele_before = 0.0;        ///< mean ELE output in the 5 s before the failure
  double ele_failed_max = 0.0;    ///< max |ELE output| while failed
  float stuck = 0.0F;             ///< the failed actuator's stuck value, from the app
  bool released = false;          ///< the actuator passes through again after the release
};

/// Straight and level at 15 m/s, 50 m; `state` (an index of the default 18-state table) fails
/// for held_us from kFailUs with `mode` on `actuator`, FW_AF_SEED = seed.
Window fly(fc::Actuator actuator, std::uint8_t state, int mode, int seed, bool failure,
           std::uint64_t held_us) {
  const std::uint64_t kReleaseUs = kFailUs + held_us;
  const std::array<fc::MissionItem, 1> mission{
      {{fc::MissionCommand::Waypoint, 8000.0F, 0.0F, 50.0F}}};
  fc::ParamStore params{fw::kParamTable};
  params.set_all(sim::sitl::sitl_param_overrides());
  EXPECT_EQ(params.set("LAUN_ALL_ON", 0.0F), fc::ParamError::None);
  EXPECT_EQ(params.set("FW_AF_SEED", static_cast<float>(seed)), fc::ParamError::None);
  const std::array<std::string_view, 5> mode_param{
      "FW_AF_MODE_AIL_L", "FW_AF_MODE_AIL_R", "FW_AF_MODE_ELE", "FW_AF_MODE_THR", "FW_AF_MODE_RUD"};
  EXPECT_EQ(params.set(mode_param[fc::index_of(actuator)], static_cast<float>(mode)),
            fc::ParamError::None);
  sim::sitl::FlightAppAutopilot app(params, mission);
  const std::array<fc::FailureTimelineEntry, 2> timeline{
      {{kFailUs - kSwitchOnUs, state}, {kReleaseUs - kSwitchOnUs, 0}}};
  EXPECT_EQ(app.app().set_failure_replay(timeline), fc::TimelineError::None);
  EXPECT_EQ(app.app().failure().table().mask(state), fc::bit_of(actuator));

  sim::sitl::Scenario sc = scenario::in_air(50.0, 15.0);
  sc.duration_s = 60.0;
  if (failure) sc.failure_switch = {{kSwitchOnUs, 3'600'000'000ULL}};
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), app, mission);
  Window w;
  int n_before = 0;
  const std::size_t a = fc::index_of(actuator);
  while (run.step()) {
    const std::uint64_t t = run.now_us();
    const fw::FlightStatus& s = app.app().status();
    if (t >= kFailUs - 5'000'000 && t < kFailUs) {
      w.ele_before += static_cast<double>(s.output[fc::Actuator::Ele]);
      ++n_before;
    }
    if (t >= kFailUs + 8000 && t < kReleaseUs) {
      const double err =
          scenario::roll_of(run.truth().q_nb) - static_cast<double>(s.attitude_sp.roll_sp_rad);
      if (std::abs(err) > w.max_bank_err_rad) {
        w.max_bank_err_rad = std::abs(err);
        w.signed_peak_rad = err;
      }
      w.max_alt_err_m = std::max(w.max_alt_err_m, std::abs(-run.truth().pos_ned.z() - 50.0));
      w.ele_failed_max = std::max(w.ele_failed_max, std::abs(double(s.output[fc::Actuator::Ele])));
      if ((s.failure_mask >> a) & 1U) w.stuck = app.app().failure().held().value[a];
    }
    if (t >= kReleaseUs + 8000 && t < kReleaseUs + 12000) {
      w.released = s.failure_mask == 0 && s.output.value[a] == s.commanded.value[a];
    }
  }
  EXPECT_EQ(run.summary().end, sim::sitl::FlightEnd::DurationElapsed) << "no crash";
  w.ele_before /= n_before;
  return w;
}

// Why 10 degrees. A hard-over aileron at +1 is half the airframe's roll authority (one of two
// ailerons) pushing one way for as long as it lasts. To cancel even half of it the healthy aileron
// needs a roll command of -0.5. PX4's roll rate loop gives u = FF * p_sp + P * (p_sp - p) + I with
// FW_RR_FF 0.5, FW_RR_P 0.05 and the integrator capped at FW_RR_IMAX 0.2, so (with p near 0) it
// needs p_sp = (0.5 - 0.2) / (0.5 + 0.05) = 0.55 rad/s, and the angle loop p_sp = err / FW_R_TC
// (0.4 s) asks for a bank error of 0.4 * 0.55 = 0.22 rad = 12.5 degrees. The airframe's own
// roll stability and the rudder take some of the load, so the test asks for 10 degrees; the same
// flight without the failure stays within 1 degree.
TEST(FailureEffectFlight, HardOverAileronAtCruiseIsARollDisturbanceTheControllerMustFight) {
  const Window clean = fly(fc::Actuator::AilL, 1, 3, 1, false, kAileronHeldUs);
  std::printf("clean: max |bank error| %.2f deg\n", clean.max_bank_err_rad / kDeg);
  EXPECT_LT(clean.max_bank_err_rad, 1.0 * kDeg);
  int signs = 0;
  for (const int seed : {1, 2, 3, 4}) {
    const Window w = fly(fc::Actuator::AilL, 1, 3, seed, true, kAileronHeldUs);
    std::printf("seed %d: AIL_L hard-over at %+.0f, max |bank error| %.2f deg (peak %+.2f)\n", seed,
                static_cast<double>(w.stuck), w.max_bank_err_rad / kDeg, w.signed_peak_rad / kDeg);
    ASSERT_EQ(std::abs(w.stuck), 1.0F) << "hard-over: at a travel limit";
    EXPECT_GT(w.max_bank_err_rad, 10.0 * kDeg) << "seed " << seed;
    // AIL_L > 0 rolls right (positive): the disturbance has the sign of the hard-over.
    EXPECT_GT(w.signed_peak_rad * static_cast<double>(w.stuck), 0.0) << "seed " << seed;
    EXPECT_TRUE(w.released) << "pass-through again after the return to ground";
    signs += w.stuck > 0.0F ? 1 : -1;
  }
  EXPECT_LT(std::abs(signs), 4) << "both signs among the four seeds";
}

TEST(FailureEffectFlight, FloatingElevatorChangesTheTrim) {
  // ELE state of the default table is index 3. The cruise trim needs some elevator; float (zero)
  // puts it at neutral, so the pitch moment balance changes and the aircraft leaves its altitude
  // by more than the 2 m the trimmed level flight holds (LevelFlight test).
  const Window clean = fly(fc::Actuator::Ele, 3, 1, 1, false, kElevatorHeldUs);
  const Window w = fly(fc::Actuator::Ele, 3, 1, 1, true, kElevatorHeldUs);
  std::printf("elevator trim %.4f; clean max |alt error| %.2f m; floating %.2f m\n", w.ele_before,
              clean.max_alt_err_m, w.max_alt_err_m);
  EXPECT_GT(std::abs(w.ele_before), 0.02) << "cruise needs elevator trim";
  EXPECT_EQ(w.ele_failed_max, 0.0) << "neutral while failed";
  EXPECT_LT(clean.max_alt_err_m, 2.0);
  EXPECT_GT(w.max_alt_err_m, 2.0);
  EXPECT_TRUE(w.released);
}

}  // namespace
