// SPDX-License-Identifier: MIT
#pragma once
// Dryden turbulence, MIL-F-8785C low-altitude form (h < 1000 ft):
//   sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4
//   L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2       (h and L in feet)
//   H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u/V) s)
//   H_v(s) = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) (L_v/V) s) / (1 + (L_v/V) s)^2, H_w likewise.
// Driven by unit-intensity white noise from a seeded generator, each output has variance sigma^2
// (the filters below are scaled so: 1/(2T) for the first order, 1/T for the second, T = L/V).
// Altitude is clamped to [10, 1000] ft. Linear components only, along the body axes; the whole
// airframe sees the same gust (no angular turbulence terms).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "sim/physics/random.hpp"

namespace sim {

class DrydenTurbulence {
 public:
  struct Intensity {
    double sigma_u = 0.0, sigma_v = 0.0, sigma_w = 0.0;     ///< m/s
    double length_u = 0.0, length_v = 0.0, length_w = 0.0;  ///< m
  };

  /// `w20_m_s`: wind speed at 20 ft (light 7.7, moderate 15.4, severe 23.1 m/s).
  static Intensity intensity(double w20_m_s, double alt_m) {
    constexpr double kFt = 0.3048;
    const double h_ft = std::clamp(alt_m / kFt, 10.0, 1000.0);
    const double d = 0.177 + 0.000823 * h_ft;
    Intensity i;
    i.sigma_w = 0.1 * w20_m_s;
    const double d04 = std::pow(d, 0.4);  // d^1.2 = (d^0.4)^3: one pow per step
    i.sigma_u = i.sigma_v = i.sigma_w / d04;
    i.length_w = h_ft * kFt;
    i.length_u = i.length_v = h_ft / (d04 * d04 * d04) * kFt;
    return i;
  }

  explicit DrydenTurbulence(double w20_m_s) : w20_m_s_(w20_m_s) {}

  /// Advances by dt_s at altitude `alt_m` and airspeed `airspeed_m_s`; returns the gust, m/s, body
  /// axes.
  const Eigen::Vector3d& step(double alt_m, double airspeed_m_s, double dt_s, Random& rng) {
    if (w20_m_s_ <= 0.0) return gust_;
    const Intensity in = intensity(w20_m_s_, alt_m);
    const double v = std::max(airspeed_m_s, 1.0);
    const double sqdt_inv = 1.0 / std::sqrt(dt_s);
    // u: first order, exact discretisation of the Gauss-Markov process.
    const double tu = in.length_u / v;
    const double a = std::exp(-dt_s / tu);
    u_ = a * u_ + std::sqrt(1.0 - a * a) * rng.gaussian();
    gust_.x() = in.sigma_u * u_;
    gust_.y() =
        second_order(v1_, v2_, in.length_v / v, in.sigma_v, dt_s, rng.gaussian() * sqdt_inv);
    gust_.z() =
        second_order(w1_, w2_, in.length_w / v, in.sigma_w, dt_s, rng.gaussian() * sqdt_inv);
    return gust_;
  }
  const Eigen::Vector3d& gust() const { return gust_; }

 private:
  /// x1' = (n - x1)/T, x2' = (x1 - x2)/T, y = sigma sqrt(T) (x2 + sqrt(3) T x2').
  static double second_order(double& x1, double& x2, double t, double sigma, double dt, double n) {
    x1 += dt / t * (n - x1);
    x2 += dt / t * (x1 - x2);
    return sigma * std::sqrt(t) * (x2 + std::sqrt(3.0) * (x1 - x2));
  }

  double w20_m_s_;
  double u_ = 0.0;  ///< normalised (unit variance) state of the u filter
  double v1_ = 0.0, v2_ = 0.0, w1_ = 0.0, w2_ = 0.0;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
};

}  // namespace sim
