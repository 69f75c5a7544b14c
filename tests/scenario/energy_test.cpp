// SPDX-License-Identifier: MIT
// Energy check: motor off, surfaces neutral, still air. Lift does no work and drag only takes,
// so the total mechanical energy (m g h + m v^2 / 2 + w' I w / 2) must never increase.
#include <gtest/gtest.h>

#include "sim/physics/aircraft_model.hpp"

namespace {

TEST(Energy, UnpoweredGlideNeverGainsEnergy) {
  sim::AircraftModel m(sim::default_airframe());
  sim::InitialState s;
  s.pos_ned = {0.0, 0.0, -150.0};
  s.vel_ned = {20.0, 0.0, 0.0};    // faster than the glide speed: a phugoid to damp out
  s.rates_frd = {0.3, 0.2, -0.1};  // and some rotation for the surfaces to damp
  m.reset(s);
  const fc::ActuatorCommands neutral{};
  double e_prev = m.total_energy_j();
  const double e0 = e_prev;
  double worst_gain = -1e9;
  for (int k = 1; k <= 30'000; ++k) {  // 30 s at 1 kHz
    ASSERT_TRUE(
        m.step(neutral, Eigen::Vector3d::Zero(), 0.001, static_cast<std::uint64_t>(k) * 1000));
    const double e = m.total_energy_j();
    worst_gain = std::max(worst_gain, e - e_prev);
    e_prev = e;
  }
  std::printf("energy: %.2f J -> %.2f J over 30 s, largest one-step change %+.3e J\n", e0, e_prev,
              worst_gain);
  EXPECT_LE(worst_gain, 1e-9 * e0);
  EXPECT_LT(e_prev, e0 - 100.0) << "the glide loses energy";
}

}  // namespace
