// SPDX-License-Identifier: MIT
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/physics/dryden_turbulence.hpp"
#include "sim/physics/random.hpp"

namespace sim {

/// Wind = steady wind (NED) + Dryden gusts (generated along the body axes, returned in NED).
class WindField {
 public:
  /// `steady_ned`: m/s, the velocity of the air (wind *to*), NED. `w20_m_s` <= 0: no turbulence.
  WindField(const Eigen::Vector3d& steady_ned, double w20_m_s, std::uint64_t seed)
      : steady_ned_(steady_ned), dryden_(w20_m_s), rng_(seed) {}

  /// Advances the gusts by dt_s; returns the total wind, m/s, NED.
  Eigen::Vector3d step(double alt_m, double airspeed_m_s, const Eigen::Quaterniond& q_nb, double dt_s) {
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
