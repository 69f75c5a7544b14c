// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/physics/dryden_turbulence.hpp"
#include "sim/physics/random.hpp"

namespace sim {

/// Wind = steady wind (NED) + Dryden gusts (generated along the body axes, returned in NED).
/// Stepped once per control period (250 Hz by default) and held in between: the shaping filters'
/// shortest time constant is L_w / V >= 3.05 m / 40 m/s = 76 ms (altitude clamped to 10 ft), so a
/// 4 ms step is at most 0.053 of it, and their output has rolled off by the 125 Hz Nyquist rate.
class WindField {
 public:
  /// `steady_ned`: m/s, the velocity of the air (wind *to*), NED. `w20_m_s` <= 0: no turbulence.
  WindField(const Eigen::Vector3d& steady_ned, double w20_m_s, std::uint64_t seed)
      : steady_ned_(steady_ned), dryden_(w20_m_s), rng_(seed) {}

  /// Advances the gusts by dt_s (the period it is held for); returns the total wind, m/s, NED.
  Eigen::Vector3d step(double alt_m, double airspeed_m_s, const Eigen::Quaterniond& q_nb,
                       double dt_s) {
    return steady_ned_ + q_nb * dryden_.step(alt_m, airspeed_m_s, dt_s, rng_);
  }
  const Eigen::Vector3d& steady_ned() const { return steady_ned_; }
  const Eigen::Vector3d& gust_frd() const { return dryden_.gust(); }

 private:
  Eigen::Vector3d steady_ned_;
  DrydenTurbulence dryden_;
  Random rng_;
};

}  // namespace sim
