// SPDX-License-Identifier: MIT
// The onboard estimator in shadow mode: the flight application flies the rectangle mission on
// the true state (pinned: the comparison needs a flight the estimate does not steer) while a
// filter of its own (shared/estimation) takes the simulator's sensor samples each tick. Its output
// is compared with the truth of the same instant: attitude error after alignment, horizontal
// position error, wind error from 60 s on, and the normalised estimation error squared (NEES) of
// attitude and position against the 95% chi-square bounds for 3 degrees of freedom. The NEES is
// taken where the covariance belongs: the filter's state at its delayed horizon against the truth
// of that instant (the output predictor at the current time has no covariance of its own).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <stdexcept>
#include <string>
#include <utility>

#include "scenario_fixture.hpp"
#include "sim/physics/atmosphere.hpp"
#include "sim/sitl/estimator_feed.hpp"
#include "sim/sitl/missions.hpp"

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// The chi-square distribution with 3 degrees of freedom: its 2.5% and 97.5% quantiles (the
// two-sided 95% interval) and its 95% quantile (the upper 95% bound).
constexpr double kChi2Lo3 = 0.2158;
constexpr double kChi2Hi3 = 9.3484;
constexpr double kChi2Upper95_3 = 7.8147;
// The two-sided 95% intervals of chi-square with 2 and 1 degrees of freedom (the horizontal and
// vertical parts of the position NEES, printed to tell where a failure lies).
constexpr double kChi2Lo2 = 0.0506, kChi2Hi2 = 7.3778;
constexpr double kChi2Lo1 = 0.000982, kChi2Hi1 = 5.0239;
// The consistency criterion: at least this fraction of the samples under the upper 95% bound, for
// attitude and for position. One-sided because EKF2's measurement noises are set for real sensors
// and lie above the simulator's (magnetometer 0.05 G against 0.0004 G, GPS velocity 0.5 m/s
// against 0.1 m/s, barometer 2 m against some 0.1 m), so the filter is conservative by design and
// its NEES falls below the lower bound; what breaks a Kalman filter is overconfidence, the NEES
// above the upper bound (good samples gated out, fusions overweighted). 95%, the bound's own
// fraction: over seeds 1..20 the worst is 98.7% (position, seed 20; shared/estimation/README.md,
// consistency), and EKF2's ACC_B_NOISE gives 61.8% on seed 3.
constexpr double kNeesMinUnderUpper = 0.95;
// The matched filter's criteria (NoiseModel::Matched), a consistent filter giving 95% inside the
// two-sided 95% interval and 2.5% above it. Position at least 90% inside (the figure;
// seeds 1..20 give 93.8-97.4% since GPS position and the barometer are carried to the state's
// time). Attitude at least 80% inside: seeds 1..20 give 85.3-98.9%, what is missing lies under the
// lower bound (conservative: the gyro and magnetometer noises are inflated above the sensors',
// README). Overconfidence, the fraction above the interval, at most 5% for both: seeds 1..20 give
// position 0.9-4.2% and attitude 0.0-2.6%; before the carry the position's was 5.8-13.6% (6.5% on
// seed 11, the suite's), which the inside criterion alone did not catch.
constexpr double kNeesMinInsideMatchedPos = 0.90;
constexpr double kNeesMinInsideMatchedAtt = 0.80;
constexpr double kNeesMaxOverMatched = 0.05;

struct ShadowResult {
  double align_s = -1.0;
  double att_rms_deg = 0.0, att_max_deg = 0.0;
  double att_max_at_s = 0.0;        ///< when the largest attitude error was seen
  double att_max_flight_deg = 0.0;  ///< from 10 s on (after the launch transient)
  double pos_rms_m = 0.0;
  double outage_max_pos_err_m = 0.0;  ///< horizontal, during the GPS outage
  double wind_max_err_m_s = 0.0;      ///< from 60 s on
  // NEES fractions: inside the two-sided 95% interval, under the upper 95% bound.
  double nees_att_inside = 0.0, nees_pos_inside = 0.0;
  double nees_att_under = 0.0, nees_pos_under = 0.0;
  double nees_att_over = 0.0, nees_pos_over = 0.0;  ///< above the two-sided interval
  // The position NEES split: horizontal (2 dof) and vertical (1 dof) inside their intervals.
  double nees_hor_inside = 0.0, nees_vert_inside = 0.0;
  /// The delayed state's mean position error along the ground track (truth - estimate, positive:
  /// the estimate trails the truth), over the samples faster than 5 m/s over ground, m: a bias
  /// here is a lag (a measurement fused at a later state than its time of validity).
  double along_track_mean_m = 0.0;
  /// The delayed state's down error, RMS, against the RMS of its sigma, m.
  double vert_err_rms_m = 0.0, vert_sigma_rms_m = 0.0;
  std::size_t nees_samples = 0;
  double datum_shift_m = 0.0;  ///< the filter's height zero above home (ShadowOptions::baro_datum)
  std::size_t nees_no_truth = 0;  ///< delayed-horizon times with no truth recorded (must be 0)
  std::size_t samples = 0;
  fc::EkfStatus status;
  sim::sitl::FlightSummary summary;
};

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.angle() * aa.axis();
}

/// GPS samples dropped inside [from, to), us (none by default).
struct GpsOutage {
  std::uint64_t from_us = 0, to_us = 0;
};

/// The estimator's noise model: the product's (EKF2's defaults) or matched to the simulator.
enum class NoiseModel : std::uint8_t { Ekf2Defaults, Matched };

/// The EKF2 noise parameters that match the simulated sensors (`sensors`, their models in
/// sim/physics/sensor_suite.cpp), in EKF2's units and conventions (shared/estimation/README.md,
/// "Matched noise", derives each). The process noises are applied as (dt·σ)² per filter step, so
/// a white density N (per √Hz) or a walk density W is σ = N / √dt; the measurement noises are one
/// sigma per sample.
fc::EkfConfig matched_noise(fc::EkfConfig c, const sim::SensorSuite::Config& sensors) {
  const sim::SensorNoise& n = sensors.noise_params;
  const double step_s = static_cast<double>(fc::Ekf::kFilterPeriodUs) * 1e-6;
  const double root_step = std::sqrt(step_s);
  // The gyro's white noise alone would be 3.8e-3 rad/s, but the simulated IMU samples the rate at
  // the tick's start rather than integrating it over the tick, so each step also errs by about
  // half the angular acceleration times dt² (the catapult, the roll-ins), which white noise does
  // not cover: 3.8e-3 left the attitude above the interval for 25% of seed 11's samples; EKF2's
  // 0.015 is kept (measured, README).
  c.gyro_noise_rad_s = 0.015F;
  c.accel_noise_m_s2 = static_cast<float>(n.accel_noise_density / root_step);
  c.gyro_bias_noise_rad_s2 = static_cast<float>(n.gyro_random_walk / root_step);
  c.accel_bias_noise_m_s3 = static_cast<float>(n.accel_random_walk / root_step);
  c.gps_pos_noise_m = static_cast<float>(n.gps_pos_noise_m);
  c.gps_vel_noise_m_s = static_cast<float>(n.gps_vel_noise_m_s);
  // Pa to m: dh = dp / (rho g) at the home altitude (the flight stays within 60 m of it).
  const double rho = sim::Atmosphere::density(sensors.home_alt_msl_m);
  c.baro_noise_m = static_cast<float>(n.baro_noise_pa / (rho * sim::Atmosphere::kGravity));
  // 4e-4 G of noise, plus the IMU's stamp: the filter's state stamped t is the truth 4 ms later
  // (the sample at t is integrated over the tick after it) while the magnetometer samples at t,
  // so at 0.5 rad/s the field seen differs by 0.5 · 0.004 · 0.48 G, about 1e-3 G; at 4e-4 a
  // sixteenth of the samples was gated out (253 of 3995 on seed 11), at 1e-3 some 15.
  c.mag_noise_gauss = 1e-3F;
  // The pitot's noise is dq / (rho V), 0.027 m/s at the 15 m/s cruise, but it measures the air
  // along the body x axis, V cos(alpha) cos(beta), where the filter predicts the whole airspeed
  // V: an error the size of V (1 - cos alpha) that follows the flight. At 0.027 m/s the wind
  // came out 2.4-2.7 m/s wrong (most samples gated out); 0.3 m/s, measured, covers it (README).
  c.eas_noise_m_s = 0.3F;
  return c;
}

struct ShadowOptions {
  GpsOutage outage{};
  bool trace = false;             ///< print the delayed state's position error and sigma every 5 s
  float accel_bias_noise = 0.0F;  ///< EKF2_ACC_B_NOISE instead of the model's when > 0
  NoiseModel noise = NoiseModel::Ekf2Defaults;
  /// Noise parameters overridden after the model, "name=value,..." (FWFAIL_SHADOW_SET; names
  /// in set_noise()), for the sweep's experiments.
  std::string overrides{};
  /// The vertical NEES against the truth in the filter's height datum (its zero is the barometer's
  /// reading at alignment; shared/estimation/README.md, consistency) rather than home's.
  bool baro_datum = true;
};

/// Sets one noise parameter by its EKF2 name's tail (gyr, acc, gyr_b, acc_b, mag_e, mag_b, wind,
/// gps_p, gps_v, baro, mag, eas, beta); false for an unknown name.
bool set_noise(fc::EkfConfig& c, const std::string& name, float value) {
  const std::pair<const char*, float*> fields[] = {{"gyr", &c.gyro_noise_rad_s},
                                                   {"acc", &c.accel_noise_m_s2},
                                                   {"gyr_b", &c.gyro_bias_noise_rad_s2},
                                                   {"acc_b", &c.accel_bias_noise_m_s3},
                                                   {"mag_e", &c.mag_earth_noise_gauss_s},
                                                   {"mag_b", &c.mag_body_noise_gauss_s},
                                                   {"wind", &c.wind_noise_m_s2},
                                                   {"gps_p", &c.gps_pos_noise_m},
                                                   {"gps_v", &c.gps_vel_noise_m_s},
                                                   {"baro", &c.baro_noise_m},
                                                   {"mag", &c.mag_noise_gauss},
                                                   {"eas", &c.eas_noise_m_s},
                                                   {"beta", &c.beta_noise_rad}};
  for (const auto& [key, field] : fields) {
    if (name == key) {
      *field = value;
      return true;
    }
  }
  return false;
}

/// Applies "name=value,..." (set_noise()); a malformed entry or unknown name throws, naming it.
void apply_overrides(fc::EkfConfig& c, const std::string& list) {
  std::size_t at = 0;
  while (at < list.size()) {
    const std::size_t end = std::min(list.find(',', at), list.size());
    const std::string item = list.substr(at, end - at);
    const std::size_t eq = item.find('=');
    char* tail = nullptr;
    const float value = eq == std::string::npos ? 0.0F : std::strtof(item.c_str() + eq + 1, &tail);
    if (eq == std::string::npos || tail == nullptr || *tail != '\0' ||
        !set_noise(c, item.substr(0, eq), value))
      throw std::invalid_argument("FWFAIL_SHADOW_SET: bad entry '" + item + "'");
    at = end + 1;
  }
}

ShadowResult fly_shadow(const sim::sitl::Scenario& sc, const ShadowOptions& opt = {}) {
  const GpsOutage outage = opt.outage;
  const bool trace = opt.trace;
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission);
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  const sim::SensorSuite::Config sensors = sim::sitl::sensor_config(sc);
  fc::EkfConfig config = sim::sitl::ekf_config_for(sensors);
  if (opt.noise == NoiseModel::Matched) config = matched_noise(config, sensors);
  if (opt.accel_bias_noise > 0.0F) config.accel_bias_noise_m_s3 = opt.accel_bias_noise;
  apply_overrides(config, opt.overrides);
  fc::Ekf ekf(config);
  const double dt = 1.0 / (sc.physics_rate_hz / static_cast<double>(sc.control_divider));
  ShadowResult r;
  double att_sq = 0.0, pos_sq = 0.0;
  std::size_t att_in = 0, pos_in = 0, att_under = 0, pos_under = 0;
  std::size_t att_over = 0, pos_over = 0, hor_in = 0, vert_in = 0;
  double along_sum = 0.0, vert_sq = 0.0, vert_var = 0.0;
  std::size_t along_n = 0;
  std::deque<sim::TruthState> history;  // the last ticks' truth, over the filter's horizon
  std::uint64_t next_trace_us = 0;
  double last_baro_alt_m = sensors.home_alt_msl_m;  // the newest barometer sample, MSL
  double datum_shift_m = 0.0;                       // the filter's height zero above home's
  for (;;) {
    const sim::TruthState truth = run.truth();  // the instant the sensors sample this tick
    if (!run.step()) break;
    history.push_back(truth);
    if (history.size() > 64) history.pop_front();  // 256 ms at 250 Hz, beyond the 200 ms buffer
    sim::SensorSample sensed = run.sensors();
    const bool no_gps = truth.time_us >= outage.from_us && truth.time_us < outage.to_us;
    if (no_gps) sensed.gps_fresh = false;
    // The drivers' input and the application's feed, on a filter of its own (`landed` unused).
    // The primary IMU: nothing fails here, so the application's voter would select it.
    const fw::SensorInput in = sim::sitl::sensor_input(sensed, dt, false);
    fw::feed(ekf, in, in.imu);
    if (sensed.baro_fresh) last_baro_alt_m = sensed.baro_alt_m;
    const fc::EkfOutput& out = ekf.output();
    if (!out.valid) continue;
    if (r.align_s < 0.0) {
      r.align_s = static_cast<double>(truth.time_us) * 1e-6;
      // The filter's height is the barometer's altitude less its reading at alignment.
      if (opt.baro_datum) datum_shift_m = last_baro_alt_m - sensors.home_alt_msl_m;
      r.datum_shift_m = datum_shift_m;
    }
    ++r.samples;
    // Attitude error as a rotation vector in NED (the filter's error convention).
    const Eigen::Vector3d e_att = rotation_vector(truth.q_nb * out.q_nb.cast<double>().conjugate());
    const double att_deg = e_att.norm() * kRadToDeg;
    att_sq += att_deg * att_deg;
    if (att_deg > r.att_max_deg) {
      r.att_max_deg = att_deg;
      r.att_max_at_s = static_cast<double>(truth.time_us) * 1e-6;
    }
    if (truth.time_us >= 10'000'000) r.att_max_flight_deg = std::max(r.att_max_flight_deg, att_deg);
    const Eigen::Vector3d e_pos = truth.pos_ned - out.pos_ned.cast<double>();
    pos_sq += e_pos.head<2>().squaredNorm();
    if (no_gps) r.outage_max_pos_err_m = std::max(r.outage_max_pos_err_m, e_pos.head<2>().norm());
    if (truth.time_us >= 60'000'000) {
      const Eigen::Vector2d e_wind = sc.wind_ned.head<2>() - out.wind_ne_m_s.cast<double>();
      r.wind_max_err_m_s = std::max(r.wind_max_err_m_s, e_wind.norm());
    }
    // NEES of the filter's state at its delayed horizon against the truth of that instant.
    const sim::TruthState* then = nullptr;
    for (const sim::TruthState& h : history)
      if (h.time_us == ekf.time_delayed_us()) then = &h;
    if (then == nullptr) {
      ++r.nees_no_truth;
      continue;
    }
    const fc::ekf::State& x = ekf.state();
    const Eigen::Vector3d d_att = rotation_vector(then->q_nb * x.q_nb.cast<double>().conjugate());
    const Eigen::Vector3d d_pos =
        then->pos_ned + Eigen::Vector3d(0.0, 0.0, datum_shift_m) - x.pos_ned.cast<double>();
    const fc::ekf::Covariance& p = ekf.covariance();
    const Eigen::Matrix3d p_att = p.block<3, 3>(fc::ekf::kTheta, fc::ekf::kTheta).cast<double>();
    const Eigen::Matrix3d p_pos = p.block<3, 3>(fc::ekf::kPos, fc::ekf::kPos).cast<double>();
    const double nees_att = d_att.dot(p_att.ldlt().solve(d_att));
    const double nees_pos = d_pos.dot(p_pos.ldlt().solve(d_pos));
    ++r.nees_samples;
    if (trace && then->time_us >= next_trace_us) {
      next_trace_us += 5'000'000;
      std::printf(
          "  t %5.1f s: position error N %6.3f E %6.3f D %6.3f m, sigma %5.3f %5.3f %5.3f m; "
          "NEES position %6.2f, attitude %6.2f\n",
          static_cast<double>(then->time_us) * 1e-6, d_pos.x(), d_pos.y(), d_pos.z(),
          std::sqrt(p_pos(0, 0)), std::sqrt(p_pos(1, 1)), std::sqrt(p_pos(2, 2)), nees_pos,
          nees_att);
      std::printf("     attitude error %7.4f %7.4f %7.4f deg, sigma %7.4f %7.4f %7.4f deg\n",
                  d_att.x() * kRadToDeg, d_att.y() * kRadToDeg, d_att.z() * kRadToDeg,
                  std::sqrt(p_att(0, 0)) * kRadToDeg, std::sqrt(p_att(1, 1)) * kRadToDeg,
                  std::sqrt(p_att(2, 2)) * kRadToDeg);
    }
    att_in += nees_att >= kChi2Lo3 && nees_att <= kChi2Hi3 ? 1 : 0;
    pos_in += nees_pos >= kChi2Lo3 && nees_pos <= kChi2Hi3 ? 1 : 0;
    att_under += nees_att <= kChi2Upper95_3 ? 1 : 0;
    pos_under += nees_pos <= kChi2Upper95_3 ? 1 : 0;
    att_over += nees_att > kChi2Hi3 ? 1 : 0;
    pos_over += nees_pos > kChi2Hi3 ? 1 : 0;
    const Eigen::Vector2d d_hor = d_pos.head<2>();
    const double nees_hor = d_hor.dot(p_pos.topLeftCorner<2, 2>().ldlt().solve(d_hor));
    const double nees_vert = d_pos.z() * d_pos.z() / p_pos(2, 2);
    hor_in += nees_hor >= kChi2Lo2 && nees_hor <= kChi2Hi2 ? 1 : 0;
    vert_in += nees_vert >= kChi2Lo1 && nees_vert <= kChi2Hi1 ? 1 : 0;
    vert_sq += d_pos.z() * d_pos.z();
    vert_var += p_pos(2, 2);
    const Eigen::Vector2d ground_vel = then->vel_ned.head<2>();
    if (ground_vel.norm() > 5.0) {
      along_sum += ground_vel.normalized().dot(d_hor);
      ++along_n;
    }
  }
  const double n = static_cast<double>(std::max<std::size_t>(r.samples, 1));
  r.att_rms_deg = std::sqrt(att_sq / n);
  r.pos_rms_m = std::sqrt(pos_sq / n);
  const double nn = static_cast<double>(std::max<std::size_t>(r.nees_samples, 1));
  r.nees_att_inside = static_cast<double>(att_in) / nn;
  r.nees_pos_inside = static_cast<double>(pos_in) / nn;
  r.nees_att_under = static_cast<double>(att_under) / nn;
  r.nees_pos_under = static_cast<double>(pos_under) / nn;
  r.nees_att_over = static_cast<double>(att_over) / nn;
  r.nees_pos_over = static_cast<double>(pos_over) / nn;
  r.nees_hor_inside = static_cast<double>(hor_in) / nn;
  r.nees_vert_inside = static_cast<double>(vert_in) / nn;
  r.along_track_mean_m = along_sum / static_cast<double>(std::max<std::size_t>(along_n, 1));
  r.vert_err_rms_m = std::sqrt(vert_sq / nn);
  r.vert_sigma_rms_m = std::sqrt(vert_var / nn);
  r.status = ekf.status();
  r.summary = run.summary();
  return r;
}

void print(const char* what, const ShadowResult& r) {
  const fc::EkfStatus& s = r.status;
  std::printf(
      "estimator shadow (%s): %s after %.1f s, max cross-track %.1f m; aligned at %.2f s; attitude "
      "error %.3f deg RMS, "
      "%.3f deg max (at %.1f s), %.3f deg max from 10 s on; horizontal position error %.3f m RMS; "
      "wind error from 60 s on %.3f m/s max; "
      "NEES under the upper 95%% chi-square(3) bound: attitude %.1f%%, position %.1f%% (inside the "
      "two-sided 95%% interval: %.1f%%, %.1f%%; above it: %.1f%%, %.1f%%)\n"
      "  fused/rejected: gps vel %u/%u, gps pos %u/%u, baro %u/%u, mag %u/%u, airspeed %u/%u, "
      "sideslip %u/%u; resets %u (vel %u, pos %u, hgt %u)\n",
      what, std::string(sim::sitl::to_string(r.summary.end)).c_str(), r.summary.duration_s,
      r.summary.max_cross_track_m, r.align_s, r.att_rms_deg, r.att_max_deg, r.att_max_at_s,
      r.att_max_flight_deg, r.pos_rms_m, r.wind_max_err_m_s, 100.0 * r.nees_att_under,
      100.0 * r.nees_pos_under, 100.0 * r.nees_att_inside, 100.0 * r.nees_pos_inside,
      100.0 * r.nees_att_over, 100.0 * r.nees_pos_over, s.gps_vel.fused, s.gps_vel.rejected,
      s.gps_pos.fused, s.gps_pos.rejected, s.baro.fused, s.baro.rejected, s.mag.fused,
      s.mag.rejected, s.airspeed.fused, s.airspeed.rejected, s.sideslip.fused, s.sideslip.rejected,
      s.filter_reset_count, s.vel_reset_count, s.pos_reset_count, s.hgt_reset_count);
}

/// The consistency criterion (kNeesMinUnderUpper) on attitude and position.
void expect_consistent(const ShadowResult& r, const char* what) {
  EXPECT_EQ(r.nees_no_truth, 0U) << what;
  EXPECT_GT(r.nees_samples, 40'000U) << what;  // 200 s at 250 Hz, less the alignment
  EXPECT_GE(r.nees_att_under, kNeesMinUnderUpper) << what << ": attitude NEES";
  EXPECT_GE(r.nees_pos_under, kNeesMinUnderUpper) << what << ": position NEES";
}

/// The matched filter's criteria (kNeesMinInsideMatched*, kNeesMaxOverMatched) on attitude and
/// position.
void expect_consistent_two_sided(const ShadowResult& r, const char* what) {
  EXPECT_EQ(r.nees_no_truth, 0U) << what;
  EXPECT_GT(r.nees_samples, 40'000U) << what;
  EXPECT_GE(r.nees_att_inside, kNeesMinInsideMatchedAtt) << what << ": attitude NEES";
  EXPECT_GE(r.nees_pos_inside, kNeesMinInsideMatchedPos) << what << ": position NEES";
  EXPECT_LE(r.nees_att_over, kNeesMaxOverMatched) << what << ": attitude NEES above the interval";
  EXPECT_LE(r.nees_pos_over, kNeesMaxOverMatched) << what << ": position NEES above the interval";
}

sim::sitl::Scenario rectangle_scenario() {
  sim::sitl::Scenario sc;
  sc.state_source = sim::sitl::StateSource::Truth;  // shadow mode: the flight is flown on truth
  sc.seed = 11;
  sc.duration_s = 200.0;
  sc.wind_ned = {2.0, -3.0, 0.0};         // steady, 3.6 m/s
  sc.stop_when_mission_finished = false;  // loiter on after the rectangle: 140 s of wind after 60 s
  return sc;
}

TEST(EstimatorShadow, RectangleMissionOnTruthWithTheEstimatorListening) {
  const ShadowResult r = fly_shadow(rectangle_scenario());
  print("rectangle, steady wind, default sensor noise", r);
  expect_consistent(r, "seed 11");
  EXPECT_EQ(r.summary.end, sim::sitl::FlightEnd::DurationElapsed);
  EXPECT_TRUE(r.summary.mission_finished);
  EXPECT_GT(r.align_s, 0.0);
  EXPECT_LT(r.align_s, 1.0);  // aligned on the ground before the catapult fires
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.att_max_deg, 3.0);
  EXPECT_LT(r.pos_rms_m, 2.0);
  EXPECT_LT(r.wind_max_err_m_s, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

TEST(EstimatorShadow, RectangleMissionOnTheSweepsWorstSeed) {
  // Seed 4 had the largest attitude RMS of seeds 1..10 (DISABLED_SeedSweep below); about 1 s.
  sim::sitl::Scenario sc = rectangle_scenario();
  sc.seed = 4;
  const ShadowResult r = fly_shadow(sc);
  print("rectangle, steady wind, seed 4", r);
  expect_consistent(r, "seed 4");
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.att_max_deg, 3.0);
  EXPECT_LT(r.pos_rms_m, 2.0);
  EXPECT_LT(r.wind_max_err_m_s, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

TEST(EstimatorShadow, EkfsDefaultAccelBiasNoiseIsOverconfidentInHeight) {
  // Seed 3, the old worst position NEES: with EKF2's ACC_B_NOISE 3e-3 the filter's accelerometer
  // bias cannot follow the simulated IMU's walk and the height error leaves its sigma, so the
  // criterion fails; with the default (0.067, the walk's density in EKF2's per-step units) it
  // holds. About 2 s.
  sim::sitl::Scenario sc = rectangle_scenario();
  sc.seed = 3;
  const ShadowResult ekf2 = fly_shadow(sc, {.accel_bias_noise = 3e-3F});
  print("rectangle, steady wind, seed 3, EKF2's ACC_B_NOISE 3e-3", ekf2);
  EXPECT_LT(ekf2.nees_pos_under, kNeesMinUnderUpper);
  const ShadowResult r = fly_shadow(sc);
  print("rectangle, steady wind, seed 3", r);
  expect_consistent(r, "seed 3");
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.pos_rms_m, ekf2.pos_rms_m);
}

TEST(EstimatorShadow, MatchedNoiseIsInsideTheTwoSidedInterval) {
  // The same flight twice: with the product's EKF2 defaults (conservative: the one-sided
  // criterion) and with the noise matched to the simulated sensors (matched_noise()), where the
  // NEES must also stay above the lower bound (the two-sided criterion). About 2 s.
  const ShadowResult def = fly_shadow(rectangle_scenario());
  print("rectangle, steady wind, EKF2's default noise", def);
  expect_consistent(def, "default noise");
  const ShadowResult r = fly_shadow(rectangle_scenario(), {.noise = NoiseModel::Matched});
  print("rectangle, steady wind, noise matched to the simulated sensors", r);
  expect_consistent_two_sided(r, "matched noise");
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.pos_rms_m, 2.0);
  EXPECT_LT(r.wind_max_err_m_s, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

TEST(EstimatorShadow, RectangleMissionInTheExperimentsTurbulence) {
  // The experiment's default light turbulence (Dryden W20 2 m/s) on top of the steady wind: the
  // wind states follow the gusts, so the error against the steady part is larger (same bounds).
  sim::sitl::Scenario sc = rectangle_scenario();
  sc.turbulence_w20_m_s = 2.0;
  const ShadowResult r = fly_shadow(sc);
  print("rectangle, steady wind + W20 2 m/s turbulence, default sensor noise", r);
  expect_consistent(r, "turbulence");
  EXPECT_TRUE(r.summary.mission_finished);
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_LT(r.att_max_deg, 3.0);
  EXPECT_LT(r.pos_rms_m, 2.0);
  EXPECT_LT(r.wind_max_err_m_s, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

TEST(EstimatorShadow, ThirtySecondsWithoutGpsDeadReckonsOnAirspeedAndWind) {
  // GPS samples dropped from 80 s to 110 s (during the loiter): the filter carries position on
  // airspeed, heading and the learnt wind, and takes GPS back with a reset.
  const ShadowResult r =
      fly_shadow(rectangle_scenario(), {.outage = GpsOutage{80'000'000, 110'000'000}});
  print("rectangle, steady wind, GPS lost 80-110 s", r);
  std::printf("  horizontal position error during the 30 s outage: %.2f m max\n",
              r.outage_max_pos_err_m);
  expect_consistent(r, "GPS outage");
  EXPECT_GT(r.outage_max_pos_err_m, 0.0);
  EXPECT_LT(r.outage_max_pos_err_m, 5.0);
  EXPECT_LT(r.att_rms_deg, 1.0);
  EXPECT_EQ(r.status.filter_reset_count, 0U);
}

// The seed sweep (not part of the suite; about 1 s of CPU per seed): the same shadow flight over
// seeds 1..10, one line per seed, and the bounds asserted on every seed. Run with
//   build/host/tests/scenario/estimator_shadow_test --gtest_also_run_disabled_tests
//     --gtest_filter='*SeedSweep*'   (one command line)
// (FWFAIL_SHADOW_SEEDS=first-last changes the range; FWFAIL_SHADOW_TURBULENCE=2 adds W20
// turbulence; FWFAIL_SHADOW_TRACE=1 prints each flight's position and attitude error and sigma
// every 5 s, before its line; FWFAIL_SHADOW_NOISE=matched flies matched_noise() and asserts the
// two-sided criterion instead of the one-sided; FWFAIL_SHADOW_SET=mag=1e-3,eas=0.3 overrides
// noise parameters (set_noise()); FWFAIL_SHADOW_HOME_DATUM=1 takes the vertical NEES against home's
// height instead of the filter's datum). Columns: *_ub under the upper 95% bound, *_2s inside the
// two-sided interval, *_over above it, hor_2s and vert_2s the position's horizontal (2 dof) and
// vertical (1 dof) parts inside theirs, along_m the delayed state's mean error along the ground
// track (positive: trailing the truth; a lag), vert_rms_m and vert_sig_m its down error's RMS and
// its sigma's, datum_m the filter's height zero above home.
TEST(EstimatorShadow, DISABLED_SeedSweep) {
  unsigned first = 1, last = 10;
  if (const char* env = std::getenv("FWFAIL_SHADOW_SEEDS")) {
    ASSERT_EQ(std::sscanf(env, "%u-%u", &first, &last), 2)
        << "FWFAIL_SHADOW_SEEDS must be first-last, e.g. 1-10, not " << env;
    ASSERT_LE(first, last) << "FWFAIL_SHADOW_SEEDS: first > last";
  }
  double turbulence = 0.0;
  if (const char* env = std::getenv("FWFAIL_SHADOW_TURBULENCE")) turbulence = std::atof(env);
  const bool trace = std::getenv("FWFAIL_SHADOW_TRACE") != nullptr;
  NoiseModel noise = NoiseModel::Ekf2Defaults;
  if (const char* env = std::getenv("FWFAIL_SHADOW_NOISE")) {
    ASSERT_TRUE(std::string(env) == "matched" || std::string(env) == "default")
        << "FWFAIL_SHADOW_NOISE must be matched or default, not " << env;
    if (std::string(env) == "matched") noise = NoiseModel::Matched;
  }
  const bool baro_datum = std::getenv("FWFAIL_SHADOW_HOME_DATUM") == nullptr;
  const char* set_env = std::getenv("FWFAIL_SHADOW_SET");
  const std::string overrides = set_env != nullptr ? set_env : "";
  double worst_rms = 0.0, worst_max = 0.0, worst_pos = 0.0, worst_wind = 0.0;
  double worst_att_under = 1.0, worst_pos_under = 1.0;
  std::printf(
      "seed  att_rms_deg  att_max_deg (at s)  att_max_10s_deg  pos_rms_m  wind_err_m_s  "
      "nees_att_ub  nees_pos_ub  nees_att_2s  nees_pos_2s  att_over  pos_over  hor_2s  vert_2s  "
      "along_m  vert_rms_m  vert_sig_m  datum_m  resets  mag_rej  gps_rej\n");
  for (unsigned seed = first; seed <= last; ++seed) {
    sim::sitl::Scenario sc = rectangle_scenario();
    sc.seed = seed;
    sc.turbulence_w20_m_s = turbulence;
    const ShadowResult r = fly_shadow(
        sc, {.trace = trace, .noise = noise, .overrides = overrides, .baro_datum = baro_datum});
    std::printf(
        "%4u  %11.3f  %11.3f (%5.1f)  %15.3f  %9.3f  %12.3f  %10.1f%%  %10.1f%%  %10.1f%%  "
        "%10.1f%%  %7.1f%%  %7.1f%%  %5.1f%%  %6.1f%%  %7.3f  %10.3f  %10.3f  %7.3f  %6u  %7u  "
        "%7u\n",
        seed, r.att_rms_deg, r.att_max_deg, r.att_max_at_s, r.att_max_flight_deg, r.pos_rms_m,
        r.wind_max_err_m_s, 100.0 * r.nees_att_under, 100.0 * r.nees_pos_under,
        100.0 * r.nees_att_inside, 100.0 * r.nees_pos_inside, 100.0 * r.nees_att_over,
        100.0 * r.nees_pos_over, 100.0 * r.nees_hor_inside, 100.0 * r.nees_vert_inside,
        r.along_track_mean_m, r.vert_err_rms_m, r.vert_sigma_rms_m, r.datum_shift_m,
        r.status.filter_reset_count, r.status.mag.rejected,
        r.status.gps_pos.rejected + r.status.gps_vel.rejected);
    worst_rms = std::max(worst_rms, r.att_rms_deg);
    worst_max = std::max(worst_max, r.att_max_deg);
    worst_pos = std::max(worst_pos, r.pos_rms_m);
    worst_wind = std::max(worst_wind, r.wind_max_err_m_s);
    EXPECT_LT(r.att_rms_deg, 1.0) << "seed " << seed;
    // The product's bound: with the matched noise the first second, on the ground, reaches up
    // to 5.7° (seed 11 of 1..20; README, Measured in SITL), so only the default asserts it.
    if (noise == NoiseModel::Ekf2Defaults) {
      EXPECT_LT(r.att_max_deg, 3.0) << "seed " << seed;
    }
    EXPECT_LT(r.pos_rms_m, 2.0) << "seed " << seed;
    EXPECT_LT(r.wind_max_err_m_s, 1.0) << "seed " << seed;
    EXPECT_EQ(r.status.filter_reset_count, 0U) << "seed " << seed;
    if (noise == NoiseModel::Matched) {
      expect_consistent_two_sided(r, ("seed " + std::to_string(seed)).c_str());
    } else {
      expect_consistent(r, ("seed " + std::to_string(seed)).c_str());
    }
    worst_att_under = std::min(worst_att_under, r.nees_att_under);
    worst_pos_under = std::min(worst_pos_under, r.nees_pos_under);
  }
  std::printf(
      "worst over seeds %u-%u: attitude %.3f deg RMS, %.3f deg max; position %.3f m RMS; "
      "wind %.3f m/s; NEES under the upper 95%% bound: attitude %.1f%%, position %.1f%%\n",
      first, last, worst_rms, worst_max, worst_pos, worst_wind, 100.0 * worst_att_under,
      100.0 * worst_pos_under);
}

TEST(EstimatorFlight, RectangleMissionFlownOnTheEstimate) {
  // The flight application's own estimator (Scenario::state_source Estimate): the controllers
  // fly on its output instead of the truth. Same mission, wind and seed as above.
  const sim::sitl::Scenario sc_truth = rectangle_scenario();
  sim::sitl::Scenario sc = sc_truth;
  sc.state_source = sim::sitl::StateSource::Estimate;
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission);
  sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
  const fc::Ekf& ekf = app->app().estimator();
  double max_alt_after_climb = 0.0, att_sq = 0.0, pos_sq = 0.0;
  std::size_t n = 0;
  for (;;) {
    const sim::TruthState truth = run.truth();
    if (!run.step()) break;
    if (truth.time_us > 30'000'000)
      max_alt_after_climb = std::max(max_alt_after_climb, -run.truth().pos_ned.z());
    const fc::EkfOutput& out = ekf.output();
    if (!out.valid) continue;
    const double att =
        rotation_vector(truth.q_nb * out.q_nb.cast<double>().conjugate()).norm() * kRadToDeg;
    att_sq += att * att;
    pos_sq += (truth.pos_ned - out.pos_ned.cast<double>()).head<2>().squaredNorm();
    ++n;
  }
  const auto& s = run.summary();
  const double nd = static_cast<double>(std::max<std::size_t>(n, 1));
  std::printf(
      "flown on the estimate: %s after %.1f s, mission %s, max cross-track %.1f m, max altitude "
      "after the climb %.1f m; estimator attitude error %.3f deg RMS, position %.3f m RMS; "
      "resets %u\n",
      std::string(sim::sitl::to_string(s.end)).c_str(), s.duration_s,
      s.mission_finished ? "finished" : "not finished", s.max_cross_track_m, max_alt_after_climb,
      std::sqrt(att_sq / nd), std::sqrt(pos_sq / nd), ekf.status().filter_reset_count);
  EXPECT_TRUE(s.mission_finished);
  EXPECT_FALSE(s.crashed);
  EXPECT_EQ(s.faults, 0U);
  // The same flight on truth (the loiter after the rectangle is not on its legs, hence ~50 m).
  const ShadowResult on_truth = fly_shadow(sc_truth);
  std::printf("the same flight on truth: max cross-track %.1f m\n",
              on_truth.summary.max_cross_track_m);
  EXPECT_LT(s.max_cross_track_m, on_truth.summary.max_cross_track_m + 5.0);
  EXPECT_NEAR(max_alt_after_climb, 40.0, 5.0);
  EXPECT_LT(std::sqrt(att_sq / nd), 1.0);
  EXPECT_LT(std::sqrt(pos_sq / nd), 2.0);
  EXPECT_EQ(ekf.status().filter_reset_count, 0U);
}

TEST(EstimatorFlight, EstimateNeedsAGroundAlignment) {
  // The flight application estimates, but an in-air start leaves it no ground to align on.
  const auto mission = sim::sitl::rectangle_mission();
  auto app = scenario::flight_app(mission, /*in_air=*/true);
  sim::sitl::Scenario sc = scenario::in_air(50.0, 15.0);
  sc.state_source = sim::sitl::StateSource::Estimate;
  try {
    sim::sitl::SitlRunner run(sc, sim::default_airframe(), *app, mission);
    ADD_FAILURE() << "an in-air start on the estimate was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("catapult"), std::string::npos) << e.what();
  }
  scenario::FixedCommands idle(fc::ActuatorCommands{});
  EXPECT_THROW(sim::sitl::SitlRunner(sc, sim::default_airframe(), idle, {}), std::invalid_argument);
}

}  // namespace
