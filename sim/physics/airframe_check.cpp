// SPDX-License-Identifier: MIT
#include "sim/physics/airframe_check.hpp"

#include <fmt/core.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "sim/physics/atmosphere.hpp"

namespace sim {
namespace {

using L = AirframeLimits;

/// Collects the first problem; later checks are skipped once one is found.
class Checker {
 public:
  void range(const std::string& key, double v, double lo, double hi, const char* unit = "") {
    if (problem_) return;
    if (!std::isfinite(v)) {
      fail(key, "must be finite");
    } else if (v < lo || v > hi) {
      fail(key, fmt::format("{:g}{} is outside [{:g}, {:g}]{}", v, unit, lo, hi, unit));
    }
  }
  void offset(const std::string& key, const Eigen::Vector3d& v) {
    for (int i = 0; i < 3 && !problem_; ++i) {
      if (!std::isfinite(v[i]) || std::abs(v[i]) > L::kMaxOffsetM) {
        fail(key, fmt::format("component {} = {:g} m is beyond +-{:g} m of the CG", i, v[i],
                              L::kMaxOffsetM));
      }
    }
  }
  void unit(const std::string& key, const Eigen::Vector3d& v) {
    if (!problem_ && !(v.allFinite() && std::abs(v.norm() - 1.0) <= 1e-6))
      fail(key, "must be a unit vector");
  }
  void fail(const std::string& key, std::string problem) {
    if (!problem_) problem_ = AirframeProblem{key, std::move(problem)};
  }
  bool failed() const { return problem_.has_value(); }
  std::optional<AirframeProblem> result() const { return problem_; }

 private:
  std::optional<AirframeProblem> problem_;
};

void check_inertia(Checker& c, const Airframe& a) {
  const std::string key = "inertia_kg_m2";
  c.range(key + ".ixx", a.ixx, L::kMinInertiaKgM2, L::kMaxInertiaKgM2, " kg m^2");
  c.range(key + ".iyy", a.iyy, L::kMinInertiaKgM2, L::kMaxInertiaKgM2, " kg m^2");
  c.range(key + ".izz", a.izz, L::kMinInertiaKgM2, L::kMaxInertiaKgM2, " kg m^2");
  c.range(key + ".ixy", a.ixy, -L::kMaxInertiaKgM2, L::kMaxInertiaKgM2, " kg m^2");
  c.range(key + ".ixz", a.ixz, -L::kMaxInertiaKgM2, L::kMaxInertiaKgM2, " kg m^2");
  c.range(key + ".iyz", a.iyz, -L::kMaxInertiaKgM2, L::kMaxInertiaKgM2, " kg m^2");
  if (c.failed()) return;
  Eigen::Matrix3d inertia;
  inertia << a.ixx, a.ixy, a.ixz, a.ixy, a.iyy, a.iyz, a.ixz, a.iyz, a.izz;
  const Eigen::Vector3d p =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();  // ascending
  if (!(p[0] >= L::kMinInertiaKgM2)) {
    c.fail(key,
           fmt::format(
               "inertia tensor must be positive definite with principal moments >= {:g} kg m^2 "
               "(smallest {:g})",
               L::kMinInertiaKgM2, p[0]));
    return;
  }
  // A real mass distribution: each principal moment is at most the sum of the other two.
  if (p[2] > (p[0] + p[1]) * (1.0 + 1e-9)) {
    c.fail(key,
           fmt::format("principal moments {:g}, {:g}, {:g} kg m^2 break the triangle inequality "
                       "(no mass distribution has them)",
                       p[0], p[1], p[2]));
    return;
  }
  const double gyration = std::sqrt(p[2] / a.mass_kg);
  if (gyration > L::kMaxGyrationRadiusM) {
    c.fail(key, fmt::format("radius of gyration sqrt(I/m) = {:g} m is beyond {:g} m", gyration,
                            L::kMaxGyrationRadiusM));
  }
}

void check_surface(Checker& c, const SurfaceDef& s, const std::string& k) {
  c.range(k + ".area_m2", s.area_m2, L::kMinAreaM2, L::kMaxAreaM2, " m^2");
  c.range(k + ".chord_m", s.chord_m, L::kMinLengthM, L::kMaxLengthM, " m");
  c.offset(k + ".cp_frd_m", s.cp_frd);
  c.unit(k + ".forward_frd", s.forward_frd);
  c.unit(k + ".up_frd", s.up_frd);
  if (!c.failed() && std::abs(s.forward_frd.dot(s.up_frd)) > 1e-6)
    c.fail(k + ".up_frd", "must be perpendicular to forward_frd");
  constexpr double kHalfPi = std::numbers::pi / 2;
  const double slope = L::kMaxSlopePerRad;
  c.range(k + ".alpha0_rad", s.alpha0_rad, -kHalfPi, kHalfPi, " rad");
  c.range(k + ".cla", s.cla, 0.0, slope);
  c.range(k + ".alpha_stall_rad", s.alpha_stall_rad, 0.01, kHalfPi, " rad");
  c.range(k + ".cla_stall", s.cla_stall, -slope, slope);
  c.range(k + ".cd0", s.cd0, 0.0, 2.0);
  c.range(k + ".cda", s.cda, 0.0, slope);
  c.range(k + ".cda_stall", s.cda_stall, -slope, slope);
  c.range(k + ".cm0", s.cm0, -L::kMaxMomentCoeff, L::kMaxMomentCoeff);
  c.range(k + ".cma", s.cma, -slope, slope);
  c.range(k + ".plate_cl_factor", s.plate_cl_factor, 0.0, 2.0);
  c.range(k + ".cl_delta", s.cl_delta, -slope, slope);
  c.range(k + ".cd_delta", s.cd_delta, 0.0, 10.0);
  c.range(k + ".cm_delta", s.cm_delta, -slope, slope);
  if (!c.failed() && s.actuator_sign != 1.0 && s.actuator_sign != -1.0)
    c.fail(k + ".actuator_sign", "must be 1 or -1");
}

}  // namespace

std::optional<AirframeProblem> check_airframe(const Airframe& a) {
  Checker c;
  if (a.name.empty()) c.fail("name", "must be a non-empty string");
  c.range("mass_kg", a.mass_kg, L::kMinMassKg, L::kMaxMassKg, " kg");
  check_inertia(c, a);
  if (!c.failed() && a.surfaces.empty()) c.fail("surfaces", "must be a non-empty array");
  if (!c.failed() && a.surfaces.size() > L::kMaxSurfaces) {
    c.fail("surfaces", fmt::format("{} surfaces, at most {}", a.surfaces.size(), L::kMaxSurfaces));
  }
  for (std::size_t i = 0; i < a.surfaces.size() && !c.failed(); ++i) {
    if (a.surfaces[i].name.empty())
      c.fail(fmt::format("surfaces[{}].name", i), "must be a non-empty string");
    check_surface(c, a.surfaces[i], fmt::format("surfaces[{}]", i));
  }
  for (fc::Actuator act :
       {fc::Actuator::AilL, fc::Actuator::AilR, fc::Actuator::Ele, fc::Actuator::Rud}) {
    const ServoDef& s = a.servos[fc::index_of(act)];
    const std::string k = fmt::format("servos.{}", fc::kActuatorNames[fc::index_of(act)]);
    c.range(k + ".limit_rad", s.limit_rad, 0.001, std::numbers::pi / 2, " rad");
    c.range(k + ".rate_rad_s", s.rate_rad_s, L::kMinServoRateRadS, L::kMaxServoRateRadS, " rad/s");
  }
  const PropellerDef& p = a.propeller;
  c.offset("propeller.position_frd_m", p.position_frd);
  c.unit("propeller.axis_frd", p.axis_frd);
  c.range("propeller.thrust_coeff", p.thrust_coeff, 0.0, 1.0, " N/(rad/s)^2");
  c.range("propeller.max_rate_rad_s", p.max_rate_rad_s, 1.0, L::kMaxRotorRateRadS, " rad/s");
  c.range("propeller.zero_thrust_speed_m_s", p.zero_thrust_speed_m_s, L::kMinZeroThrustSpeedMS,
          L::kMaxSpeedMS, " m/s");
  c.range("propeller.tau_up_s", p.tau_up_s, L::kMinTimeConstantS, L::kMaxTimeConstantS, " s");
  c.range("propeller.tau_down_s", p.tau_down_s, L::kMinTimeConstantS, L::kMaxTimeConstantS, " s");
  c.range("propeller.moment_coeff", p.moment_coeff, -1.0, 1.0);
  if (!c.failed()) {
    const double ratio =
        p.thrust_coeff * p.max_rate_rad_s * p.max_rate_rad_s / (a.mass_kg * Atmosphere::kGravity);
    if (ratio > L::kMaxThrustToWeight) {
      c.fail("propeller.thrust_coeff",
             fmt::format("static thrust k w_max^2 is {:g} times the weight, at most {:g}", ratio,
                         L::kMaxThrustToWeight));
    }
  }
  const ContactDef& ct = a.contact;
  for (int i = 0; i < 3; ++i) {
    c.range(fmt::format("contact.box_size_m[{}]", i), ct.box_size_m[i], L::kMinLengthM,
            L::kMaxLengthM, " m");
  }
  c.offset("contact.box_offset_frd_m", ct.box_offset_frd);
  c.range("contact.friction", ct.friction, 0.0, 10.0);
  c.range("contact.crash_speed_m_s", ct.crash_speed_m_s, 1e-3, L::kMaxSpeedMS, " m/s");
  c.range("contact.crash_tilt_rad", ct.crash_tilt_rad, 0.0, std::numbers::pi, " rad");
  c.range("contact.crash_sink_rate_m_s", ct.crash_sink_rate_m_s, 1e-3, L::kMaxSpeedMS, " m/s");
  c.range("contact.crash_ground_speed_m_s", ct.crash_ground_speed_m_s, 1e-3, L::kMaxSpeedMS,
          " m/s");
  c.range("contact.crash_bank_rad", ct.crash_bank_rad, 0.0, std::numbers::pi, " rad");
  return c.result();
}

}  // namespace sim
