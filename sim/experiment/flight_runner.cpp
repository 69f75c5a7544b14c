// SPDX-License-Identifier: MIT
#include "sim/experiment/flight_runner.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "firmware/app/param_table.hpp"
#include "shared/control/euler.hpp"
#include "shared/control/pwm_mapper.hpp"
#include "shared/core/schedule.hpp"
#include "shared/failsafe/failsafe_types.hpp"
#include "shared/params/param_store.hpp"
#include "shared/ulog/flight_log.hpp"
#include "shared/ulog/log_schedule.hpp"
#include "sim/dtw/track_comparison.hpp"
#include "sim/experiment/controller_spec.hpp"
#include "sim/experiment/experiment_summary.hpp"
#include "sim/experiment/track_metrics.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_table_file.hpp"
#include "sim/io/ulog_file_sink.hpp"
#include "sim/physics/airframe.hpp"
#include "sim/physics/sensor_suite.hpp"
#include "sim/plan/map_projection.hpp"
#include "sim/sitl/flight_app_autopilot.hpp"
#include "sim/sitl/sitl_runner.hpp"

namespace sim::experiment {

namespace {

struct TrackSample {
  double t_s;
  double north_m;
  double east_m;
  double alt_m;
  std::uint8_t mask;
  std::size_t item;  ///< mission item being flown to
};

/// Ticks between samples for a rate, at least 1.
std::uint64_t divider_for(double rate_hz, std::uint64_t tick_rate_hz) {
  return std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(static_cast<double>(tick_rate_hz) / rate_hz)));
}

void set_params(fc::ParamStore& params, const std::string& what, const ParamList& list,
                std::uint32_t af_seed) {
  // The SITL airframe's own settings first (launch detection, cruise throttle), then the design's
  // (common, controller, failure profile, condition: flight_params).
  const fc::ParamBatchResult base = params.set_all(sitl::sitl_param_overrides());
  if (base.error != fc::ParamError::None) {
    throw std::runtime_error(fmt::format("SITL parameter {}: {}",
                                         sitl::sitl_param_overrides()[base.index].name,
                                         fc::to_string(base.error)));
  }
  for (const auto& [name, value] : list) {
    const fc::ParamError e = params.set(name, static_cast<float>(value));
    if (e != fc::ParamError::None) {
      throw std::runtime_error(fmt::format("{}: {} = {}: {}", what, name, value, fc::to_string(e)));
    }
  }
  const fc::ParamError e = params.set("FW_AF_SEED", static_cast<float>(af_seed));
  if (e != fc::ParamError::None)
    throw std::runtime_error(fmt::format("FW_AF_SEED = {}: {}", af_seed, fc::to_string(e)));
}

/// Software version logged as ver_sw (the project's version; CMake passes it).
constexpr std::string_view kVersion = FWFAIL_VERSION;
/// sys_uuid: every experiment flight flies the same simulated vehicle, so one id for all of them
/// (Flight Review groups logs by it).
constexpr std::string_view kSitlUuid = "000000000000000000000001";

/// Logs the flight application, the true state and the simulated sensors in PX4 v1.10's topics,
/// each at PX4 v1.10's logging interval (fc::ulog::LogSchedule), and the testbed's own topics at
/// the design's ULog rate. Nothing is logged at time 0 (the first tick): PX4's clock never reads 0,
/// and Flight Review takes a sample stamped 0 for an invalid one (kInvalidTime).
class UlogRecorder {
 public:
  static constexpr std::uint64_t kInvalidTime = 0;

  UlogRecorder(const std::filesystem::path& path, const fc::ParamStore& params,
               const fc::PwmConfig& pwm, const PlanHome& home, bool sensor_noise,
               std::uint32_t tick_us, std::uint32_t research_interval_us)
      : file_(path),
        pwm_(pwm),
        home_(home),
        projection_(home.lat_deg, home.lon_deg),
        tick_us_(tick_us),
        schedule_(research_interval_us) {
    if (sensor_noise) {
      // The SITL sensors' noise (SensorSuite's defaults) as the receiver's accuracy, 1 sigma.
      const SensorNoise n{};
      gps_pos_sigma_m_ = n.gps_pos_noise_m;
      gps_vel_sigma_m_s_ = n.gps_vel_noise_m_s;
    }
    fc::ulog::FlightLogInfo info;
    info.ver_sw = kVersion;
    info.sys_uuid = kSitlUuid;
    info.log_type = "flight";
    info.rcac_channels = fc::ulog::FlightLog::kMaxRcacChannels;
    if (log_.begin(0, info, &params) != fc::ulog::WriteError::None) {
      throw std::runtime_error(fmt::format("{}: cannot write the ULog header", path.string()));
    }
  }

  /// Called every tick: writes the topics the schedule has due at the tick's time. `v` is the
  /// true state after the tick's physics steps, at `state_us`; the app's topics carry the tick's
  /// own time. A GPS fix is logged when the simulated receiver has a fresh one.
  void sample(const fw::FlightApp& app, const fc::VehicleState& v, std::uint64_t state_us,
              const SensorSample& sensors, std::uint32_t transitions) {
    using fc::ulog::LoggedTopic;
    const fw::FlightStatus& s = app.status();
    const std::uint64_t t = s.time_us;
    const fc::ulog::LogSchedule::Mask due = schedule_.due(t);
    const auto is_due = [due](LoggedTopic topic) { return fc::ulog::LogSchedule::has(due, topic); };
    if (t == kInvalidTime) return;
    // Only on a sensor input: flown on a state, the estimator does not run.
    if (is_due(LoggedTopic::EstimatorStatus) && s.estimator_check != fw::EstimatorCheck::NotRun)
      log_.log(estimator_status(app.estimator(), t));
    if (is_due(LoggedTopic::VehicleAttitude)) {
      fc::ulog::VehicleAttitude att;
      att.timestamp = state_us;
      att.q = {v.q_nb.w(), v.q_nb.x(), v.q_nb.y(), v.q_nb.z()};
      log_.log(att);
    }
    if (is_due(LoggedTopic::VehicleAngularVelocity)) {
      fc::ulog::VehicleAngularVelocity rates;
      rates.timestamp = state_us;
      rates.timestamp_sample = state_us;
      rates.xyz = {v.rates_b.x(), v.rates_b.y(), v.rates_b.z()};
      log_.log(rates);
    }
    if (is_due(LoggedTopic::VehicleAttitudeSetpoint)) log_.log(attitude_setpoint(s));
    if (is_due(LoggedTopic::VehicleRatesSetpoint)) {
      fc::ulog::VehicleRatesSetpoint rsp;
      rsp.timestamp = t;
      rsp.roll = s.body_rate_sp.x();
      rsp.pitch = s.body_rate_sp.y();
      rsp.yaw = s.body_rate_sp.z();
      rsp.thrust_body = {s.attitude_sp.throttle_sp, 0.0F, 0.0F};
      log_.log(rsp);
    }
    if (is_due(LoggedTopic::VehicleLocalPosition)) {
      fc::ulog::VehicleLocalPosition pos;
      pos.timestamp = state_us;
      pos.ref_lat = home_.lat_deg;
      pos.ref_lon = home_.lon_deg;
      pos.ref_alt = static_cast<float>(home_.alt_amsl_m);
      pos.x = v.pos_ned.x();
      pos.y = v.pos_ned.y();
      pos.z = v.pos_ned.z();
      pos.vx = v.vel_ned.x();
      pos.vy = v.vel_ned.y();
      pos.vz = v.vel_ned.z();
      pos.yaw = fc::euler_from_quaternion(v.q_nb).yaw;
      pos.xy_valid = pos.z_valid = pos.v_xy_valid = pos.v_z_valid = true;
      pos.xy_global = pos.z_global = true;
      log_.log(pos);
    }
    if (is_due(LoggedTopic::VehicleGlobalPosition)) {
      const LatLon ll = projection_.reproject(static_cast<double>(v.pos_ned.x()),
                                              static_cast<double>(v.pos_ned.y()));
      fc::ulog::VehicleGlobalPosition gpos;
      gpos.timestamp = state_us;
      gpos.lat = ll.lat_deg;
      gpos.lon = ll.lon_deg;
      gpos.alt = static_cast<float>(home_.alt_amsl_m - static_cast<double>(v.pos_ned.z()));
      gpos.vel_n = v.vel_ned.x();
      gpos.vel_e = v.vel_ned.y();
      gpos.vel_d = v.vel_ned.z();
      gpos.yaw = fc::euler_from_quaternion(v.q_nb).yaw;
      log_.log(gpos);
    }
    if (is_due(LoggedTopic::VehicleGpsPosition) && sensors.gps_fresh) gps(sensors);
    if (is_due(LoggedTopic::VehicleStatus)) status(t, s);
    if (is_due(LoggedTopic::Airspeed)) {
      fc::ulog::Airspeed as;
      as.timestamp = state_us;
      as.indicated_airspeed_m_s = v.airspeed_ias;
      as.true_airspeed_m_s = v.airspeed_tas;
      as.air_temperature_celsius = 15.0F;  // ISA sea level: the simulator has no temperature model
      as.confidence = v.airspeed_valid ? 1.0F : 0.0F;
      log_.log(as);
    }
    if (is_due(LoggedTopic::SensorCombined)) {
      fc::ulog::SensorCombined imu;
      imu.timestamp = sensors.time_us;
      imu.gyro_rad = {static_cast<float>(sensors.gyro_frd.x()),
                      static_cast<float>(sensors.gyro_frd.y()),
                      static_cast<float>(sensors.gyro_frd.z())};
      imu.accelerometer_m_s2 = {static_cast<float>(sensors.accel_frd.x()),
                                static_cast<float>(sensors.accel_frd.y()),
                                static_cast<float>(sensors.accel_frd.z())};
      // One IMU sample per control tick: it spans the tick.
      imu.gyro_integral_dt = imu.accelerometer_integral_dt = tick_us_;
      log_.log(imu);
    }
    if (is_due(LoggedTopic::ActuatorOutputs)) {
      // PWM as the board drives it: AUX pulses of the commands after the injector, disarmed
      // pulses while the outputs are safe (fc::safe_outputs), as the firmware's main loop does.
      const fc::PwmFrame frame = pwm_.map(s.output, /*armed=*/!fc::safe_outputs(s.nav_state));
      fc::ulog::ActuatorOutputs out;
      out.timestamp = t;
      out.noutputs = static_cast<std::uint32_t>(frame.pulse_us.size());
      for (std::size_t i = 0; i < frame.pulse_us.size(); ++i)
        out.output[i] = static_cast<float>(frame.pulse_us[i]);
      log_.log(out);
    }
    if (is_due(LoggedTopic::ActuatorNormalised)) {
      fc::ulog::ActuatorNormalised norm;
      norm.timestamp = t;
      norm.commanded = s.commanded.value;
      norm.applied = s.output.value;
      log_.log(norm);
      // Held values that change without a chain transition are seen at this rate (transitions
      // themselves are logged at once, by the caller).
      failure(s, app.failure().held(), transitions);
    }
    if (is_due(LoggedTopic::RcacStatus)) {
      // One rcac_status instance per RCAC channel, in fc::RcacAxis order; the channel field
      // names it.
      for (std::uint8_t c = 0; c < fc::ulog::FlightLog::kMaxRcacChannels && c < fc::kRcacAxisCount;
           ++c) {
        const fc::RcacLogRecord r = app.rcac_log(static_cast<fc::RcacAxis>(c));
        fc::ulog::RcacStatus st;
        st.timestamp = t;
        st.z = r.z;
        st.u = r.u;
        st.rho = r.rho;
        st.trace_p = r.trace_p;
        st.resets = r.resets;
        st.channel = c;
        log_.log(st);
      }
    }
  }

  /// What flies and why, at `t_us` (at its interval, and at once when the failsafe changes it).
  void status(std::uint64_t t_us, const fw::FlightStatus& s) {
    if (t_us == kInvalidTime) return;
    fc::ulog::VehicleStatus st;
    st.timestamp = t_us;
    st.nav_state = fc::ulog::px4_nav_state(s.nav_state);
    st.failsafe = s.failsafe_causes != 0;
    st.rc_signal_lost = (s.failsafe_causes & fc::failsafe_cause::kRcLoss) != 0;
    st.data_link_lost = (s.failsafe_causes & fc::failsafe_cause::kDataLinkLoss) != 0;
    log_.log(st);
  }

  /// Called every tick. Logs the failure state at the switch-on (where the chain's step grid
  /// starts, in ground) and then whenever it differs from the last one logged: one sample per
  /// change. Nothing while the switch is off.
  void failure(const fw::FlightStatus& s, const fc::ActuatorCommands& held,
               std::uint32_t transitions) {
    fc::ulog::FailureState f;
    f.timestamp = s.time_us;
    f.transitions = transitions;
    f.held_value = held.value;
    f.state_index = s.failure_state;
    f.failed_mask = s.failure_mask;
    f.failed_components = s.failure_components;
    const bool switched_on = s.failure_switch && !switch_on_;
    switch_on_ = s.failure_switch;
    if (!s.failure_switch) return;  // the chain runs only while the switch is on
    if (!switched_on && last_failure_ && same_failure(*last_failure_, f)) return;
    log_.log(f);
    last_failure_ = f;
  }

  /// Called every tick: the geofence check's result at the first check and whenever it changes,
  /// and a breach as a warning message (PX4 v1.10's navigator sends "Geofence violation" once per
  /// breach).
  void geofence(const fw::FlightStatus& s, const fc::GeofenceConfig& cfg) {
    if (s.time_us == kInvalidTime || cfg.action == fc::GeofenceAction::None) return;
    fc::ulog::GeofenceResult g;
    g.timestamp = s.time_us;
    g.geofence_violated = s.geofence_violated;
    g.geofence_action = static_cast<std::uint8_t>(cfg.action);
    g.home_required = cfg.max_hor_dist_m > 0.0F || cfg.max_ver_dist_m > 0.0F;
    if (last_geofence_ && last_geofence_->geofence_violated == g.geofence_violated) return;
    log_.log(g);
    last_geofence_ = g;
    if (s.geofence_breaches != geofence_breaches_) {
      geofence_breaches_ = s.geofence_breaches;
      text(s.geofence_breach_us, fmt::format("Geofence violated (breach {}, GF_ACTION {})",
                                             s.geofence_breaches, g.geofence_action));
    }
  }

  void text(std::uint64_t t_us, const std::string& msg) {
    log_.log_text(fc::ulog::LogLevel::Warning, t_us, msg);
  }

  /// Logs the final failure state at the flight's end `end_us` (so a plot runs to the end, as
  /// the CSV track does), then closes the file; throws if any write failed.
  void finish(std::uint64_t end_us) {
    if (last_failure_ && end_us > last_failure_->timestamp) {
      fc::ulog::FailureState f = *last_failure_;
      f.timestamp = end_us;
      log_.log(f);
    }
    file_.close();
    if (log_.writer().failed() || log_.writer().stats().rejected != 0) {
      throw std::runtime_error(fmt::format("ULog writer: {} call(s) refused, sink failed: {}",
                                           log_.writer().stats().rejected, log_.writer().failed()));
    }
  }

 private:
  static constexpr std::uint8_t kSatellites = 10;  ///< the simulated receiver's fix

  /// A fix of the simulated GPS (at its own rate, as PX4 v1.10 logs every vehicle_gps_position).
  void gps(const SensorSample& sensors) {
    if (sensors.time_us == kInvalidTime) return;
    const LatLon ll = projection_.reproject(sensors.gps_pos_ned.x(), sensors.gps_pos_ned.y());
    const Eigen::Vector3d& vel = sensors.gps_vel_ned;
    fc::ulog::VehicleGpsPosition g;
    g.timestamp = sensors.time_us;
    g.lat = static_cast<std::int32_t>(std::llround(ll.lat_deg * 1e7));
    g.lon = static_cast<std::int32_t>(std::llround(ll.lon_deg * 1e7));
    g.alt = static_cast<std::int32_t>(
        std::llround((home_.alt_amsl_m - sensors.gps_pos_ned.z()) * 1000.0));
    g.eph = static_cast<float>(gps_pos_sigma_m_);
    g.epv = static_cast<float>(1.5 * gps_pos_sigma_m_);  // the vertical noise is 1.5x
    g.s_variance_m_s = static_cast<float>(gps_vel_sigma_m_s_);
    g.vel_m_s = static_cast<float>(std::hypot(vel.x(), vel.y()));
    g.vel_n_m_s = static_cast<float>(vel.x());
    g.vel_e_m_s = static_cast<float>(vel.y());
    g.vel_d_m_s = static_cast<float>(vel.z());
    g.cog_rad = static_cast<float>(std::atan2(vel.y(), vel.x()));
    g.fix_type = 3;  // 3D
    g.vel_ned_valid = true;
    g.satellites_used = kSatellites;
    log_.log(g);
  }

  static bool same_failure(const fc::ulog::FailureState& a, const fc::ulog::FailureState& b) {
    return a.transitions == b.transitions && a.held_value == b.held_value &&
           a.state_index == b.state_index && a.failed_mask == b.failed_mask &&
           a.failed_components == b.failed_components;
  }

  /// PX4's fixed-wing position controller publishes q_d = Quatf(Eulerf(roll, pitch, yaw)).
  static fc::ulog::EstimatorStatus estimator_status(const fc::Ekf& filter, std::uint64_t t) {
    namespace ekf = fc::ekf;
    fc::ulog::EstimatorStatus e;
    e.timestamp = t;
    const ekf::State& x = filter.state();
    std::size_t i = 0;
    const auto put = [&e, &i](const auto& v) {
      for (int k = 0; k < v.size(); ++k) e.states[i++] = v[k];
    };
    e.states[i++] = x.q_nb.w();
    put(x.q_nb.vec());
    put(x.vel_ned);
    put(x.pos_ned);
    put(x.gyro_bias_rad_s);
    put(x.accel_bias_m_s2);
    put(x.mag_earth_gauss);
    put(x.mag_body_gauss);
    put(x.wind_ne_m_s);
    // Attitude error variances in 0-2, element 3 unused; the rest at EKF2's state indices.
    const ekf::Covariance& p = filter.covariance();
    for (int k = 0; k < 3; ++k) e.covariances[static_cast<std::size_t>(k)] = p(k, k);
    for (int k = ekf::kVel; k < ekf::kNumStates; ++k)
      e.covariances[static_cast<std::size_t>(k + 1)] = p(k, k);
    const fc::EkfStatus& st = filter.status();
    e.control_mode_flags = st.control_mode_flags();
    e.mag_test_ratio = st.mag_test_ratio;
    e.vel_test_ratio = st.vel_test_ratio;
    e.pos_test_ratio = st.pos_test_ratio;
    e.hgt_test_ratio = st.hgt_test_ratio;
    e.tas_test_ratio = st.tas_test_ratio;
    e.filter_fault_flags = st.filter_fault_flags;
    e.innovation_check_flags = st.innovation_check_flags;
    return e;
  }

  static fc::ulog::VehicleAttitudeSetpoint attitude_setpoint(const fw::FlightStatus& s) {
    fc::ulog::VehicleAttitudeSetpoint sp;
    sp.timestamp = s.time_us;
    sp.roll_body = s.attitude_sp.roll_sp_rad;
    sp.pitch_body = s.attitude_sp.pitch_sp_rad;
    sp.yaw_body = s.attitude_sp.yaw_sp_rad;
    const Eigen::Quaternionf q_d = Eigen::AngleAxisf(sp.yaw_body, Eigen::Vector3f::UnitZ()) *
                                   Eigen::AngleAxisf(sp.pitch_body, Eigen::Vector3f::UnitY()) *
                                   Eigen::AngleAxisf(sp.roll_body, Eigen::Vector3f::UnitX());
    sp.q_d = {q_d.w(), q_d.x(), q_d.y(), q_d.z()};
    sp.q_d_valid = true;
    sp.thrust_body = {s.attitude_sp.throttle_sp, 0.0F, 0.0F};
    // PX4 resets all three while waiting for launch and the roll one when it leaves a loiter.
    sp.roll_reset_integral = s.attitude_sp.reset_integrals || s.attitude_sp.reset_roll_integral;
    sp.pitch_reset_integral = s.attitude_sp.reset_integrals;
    sp.yaw_reset_integral = s.attitude_sp.reset_integrals;
    return sp;
  }

  io::UlogFileSink file_;
  fc::ulog::FlightLog log_{file_.sink()};
  fc::PwmMapper pwm_;
  PlanHome home_;
  MapProjection projection_;
  std::uint32_t tick_us_;           ///< control tick: the span of one IMU sample
  fc::ulog::LogSchedule schedule_;  ///< which topics each tick writes
  double gps_pos_sigma_m_ = 0.0;    ///< per horizontal axis; 0 with the sensor noise off
  double gps_vel_sigma_m_s_ = 0.0;  ///< per axis
  std::optional<fc::ulog::FailureState> last_failure_;
  std::optional<fc::ulog::GeofenceResult> last_geofence_;
  std::uint32_t geofence_breaches_ = 0;
  bool switch_on_ = false;  ///< the failure switch at the last failure() call
};

/// The sensor faults of a flight: each sensor's first onset (the joint chain's mask) and its
/// check's first detection (FlightStatus::sensor_faults), the detection logged as text with its
/// time.
class SensorWatch {
 public:
  /// `effects`: the flight's sensor effects (FW_AF_MODE_<SNS>); a fault whose check looks for
  /// one effect counts only its sensor's onsets with that effect.
  explicit SensorWatch(const fc::SensorInjectorConfig& effects) : effects_(effects) {}

  /// `imu`: the application's IMU voters after the tick (fw::FlightApp::imu_vote()).
  void update(const fw::FlightStatus& s, const fw::ImuVote& imu, UlogRecorder& ulog) {
    const std::uint16_t sensors = s.failure_components & fc::kSensorComponents;
    for (Fault& f : faults_) {
      const bool effect_matches = !f.effect || effects_.effect[fc::index_of(f.sensor)] == *f.effect;
      if (std::isnan(f.onset_s) && effect_matches && (sensors & fc::bit_of_sensor(f.sensor)) != 0U)
        f.onset_s = static_cast<double>(s.time_us) * 1e-6;
      const std::uint64_t at = s.sensor_faults.*(f.field);
      if (at != 0 && std::isnan(f.detected_s)) {
        f.detected_s = static_cast<double>(at) * 1e-6;
        ulog.text(at, fmt::format("sensor check: {} detected", f.name));
      }
    }
    // The IMU voters' failovers, as PX4's sensors module reports them ("Gyro #0 fail: STALE!").
    if (imu.failovers != imu_failovers_) {
      imu_failovers_ = imu.failovers;
      ulog.text(imu.failover_us,
                fmt::format("IMU failover: gyro on IMU {}, accelerometer on IMU {}",
                            unsigned{imu.gyro}, unsigned{imu.accel}));
    }
    if (imu.all_failed && !imu_all_failed_logged_) {
      imu_all_failed_logged_ = true;
      ulog.text(s.time_us, "IMU: no healthy gyro or accelerometer left, flying on the last one");
    }
    if (s.gps_failure_termination_us != 0 && !termination_logged_) {
      termination_logged_ = true;
      ulog.text(s.gps_failure_termination_us,
                "GPS failure: NAV_GPSF_LT elapsed, termination requested (ignored: "
                "CBRK_FLIGHTTERM)");
    }
  }
  std::vector<SensorDetection> detections() const {
    std::vector<SensorDetection> out;
    for (const Fault& f : faults_) {
      if (!std::isnan(f.onset_s) || !std::isnan(f.detected_s))
        out.push_back({f.name, f.onset_s, f.detected_s});
    }
    return out;
  }

 private:
  struct Fault {
    const char* name;
    fc::Sensor sensor;
    std::uint64_t fw::SensorFaults::*field;
    std::optional<fc::SensorEffect> effect{};  ///< the effect its check looks for (none: any)
    double onset_s = std::numeric_limits<double>::quiet_NaN();
    double detected_s = std::numeric_limits<double>::quiet_NaN();
  };
  bool termination_logged_ = false;
  std::uint32_t imu_failovers_ = 0;
  bool imu_all_failed_logged_ = false;
  std::array<Fault, 12> faults_{{
      {"gps_dead_reckoning", fc::Sensor::Gps, &fw::SensorFaults::gps_dead_reckoning_us,
       fc::SensorEffect::Loss},
      {"gps_lost", fc::Sensor::Gps, &fw::SensorFaults::gps_lost_us, fc::SensorEffect::Loss},
      {"airspeed", fc::Sensor::Airspeed, &fw::SensorFaults::airspeed_us},
      {"baro_stuck", fc::Sensor::Baro, &fw::SensorFaults::baro_stuck_us, fc::SensorEffect::Stuck},
      // Any GPS fault: a position refused and reset after a loss is the estimator's answer too.
      {"gps_pos_rejected", fc::Sensor::Gps, &fw::SensorFaults::gps_pos_rejected_us},
      {"gps_pos_reset", fc::Sensor::Gps, &fw::SensorFaults::gps_pos_reset_us},
      {"mag_rejected", fc::Sensor::Mag, &fw::SensorFaults::mag_rejected_us},
      {"baro_drift", fc::Sensor::Baro, &fw::SensorFaults::baro_drift_us, fc::SensorEffect::Drift},
      {"gyro_stuck", fc::Sensor::Gyro, &fw::SensorFaults::gyro_stuck_us, fc::SensorEffect::Stuck},
      {"accel_stuck", fc::Sensor::Accel, &fw::SensorFaults::accel_stuck_us,
       fc::SensorEffect::Stuck},
      {"gyro_bias", fc::Sensor::Gyro, &fw::SensorFaults::gyro_bias_us, fc::SensorEffect::Offset},
      {"accel_bias", fc::Sensor::Accel, &fw::SensorFaults::accel_bias_us, fc::SensorEffect::Offset},
  }};
  fc::SensorInjectorConfig effects_;
};

std::string track_csv(const std::vector<TrackSample>& track) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "t_s,north_m,east_m,alt_m,failure_mask,item\n");
  for (const TrackSample& s : track) {
    fmt::format_to(std::back_inserter(b), "{:.3f},{:.3f},{:.3f},{:.3f},{},{}\n", s.t_s, s.north_m,
                   s.east_m, s.alt_m, s.mask, s.item);
  }
  return fmt::to_string(b);
}

}  // namespace

FlightResult fly_flight(const ExperimentDesign& design, const FlightSpec& flight,
                        const ExperimentPlan& plan, const std::filesystem::path& flights_dir) {
  const std::vector<ResolvedController> controllers = resolve_controllers(design);
  const ResolvedController& controller = controllers.at(flight.controller);
  const ConditionDef& condition = design.conditions.at(flight.condition);

  FlightResult r;
  r.id = flight_id(design, flight);
  r.controller = controller.name;
  r.condition = condition.name;
  r.seed = flight.seed;
  r.failure_seed = failure_seed(flight.seed);

  fc::ParamStore params{fw::kParamTable};
  set_params(params, fmt::format("{} in {}", controller.name, condition.name),
             flight_params(design, controller, flight.condition), r.failure_seed);
  std::optional<fc::FailureTable> table;
  if (!condition.failure_table.empty()) {
    try {
      table = load_failure_table_file(condition.failure_table).table;
    } catch (const FailureInputError& e) {
      throw std::runtime_error(fmt::format("condition '{}': {}", condition.name, e.what()));
    }
    r.failure_table_fnv1a64 = fmt::format("{:016x}", failure_table_fnv1a64(*table));
  }
  std::unique_ptr<sitl::FlightAppAutopilot> autopilot_owner;
  try {
    autopilot_owner =
        std::make_unique<sitl::FlightAppAutopilot>(params, plan.mission, table ? &*table : nullptr);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  sitl::FlightAppAutopilot& autopilot = *autopilot_owner;
  autopilot.app().load_geofence(plan.fence);

  sitl::Scenario sc;
  sc.seed = flight.seed;
  sc.duration_s = design.duration_s;
  sc.wind_ned = {design.wind_north_m_s, design.wind_east_m_s, 0.0};
  sc.turbulence_w20_m_s = design.turbulence_w20_m_s;
  // The flight application flies on its onboard estimate of the sensor samples, as on a board
  // (README: what this changed in the clean-flight spread and the failure effect).
  sc.state_source = sitl::StateSource::Estimate;
  // The servos on the board's PWM stage with the flight's own PWM_AUX_* parameters (README).
  sc.servo_pwm = autopilot.app().config().pwm;
  if (condition.failure) {
    // On from failure_on_s to past the end: the same window for every controller of this seed.
    const auto on_us = static_cast<std::uint64_t>(std::llround(design.failure_on_s * 1e6));
    const auto off_us =
        static_cast<std::uint64_t>(std::llround(design.duration_s * 1e6)) + 1'000'000U;
    sc.failure_switch.push_back({on_us, off_us});
  }
  const std::uint64_t tick_hz = sc.physics_rate_hz / sc.control_divider;
  // The design's ULog rate sets the testbed's own topics' interval (validated: at most 250 Hz).
  const auto research_interval_us = static_cast<std::uint32_t>(
      std::min(std::llround(1e6 / design.ulog_rate_hz),
               static_cast<long long>(std::numeric_limits<std::uint32_t>::max())));
  const std::uint64_t track_div = divider_for(design.track_rate_hz, tick_hz);

  const std::filesystem::path ulog_path = flights_dir / (r.id + ".ulg");
  const std::filesystem::path ulog_tmp = flights_dir / (r.id + ".ulg.tmp");
  UlogRecorder ulog{ulog_tmp,
                    params,
                    autopilot.app().config().pwm,
                    plan.home,
                    sc.sensor_noise,
                    static_cast<std::uint32_t>(1'000'000U / tick_hz),
                    research_interval_us};

  const Airframe airframe = default_airframe();
  sitl::SitlRunner runner(sc, airframe, autopilot, plan.mission);
  std::vector<TrackSample> track;
  std::uint64_t ticks = 0;
  std::uint32_t transitions = 0;
  SensorWatch sensor_watch{autopilot.app().config().sensor_failure.injector};
  std::uint32_t hgt_switches = 0;  ///< the estimator's height source changes logged
  bool running = true;
  while (running) {
    running = runner.step();
    const fw::FlightStatus& s = autopilot.app().status();
    const TruthState& truth = runner.truth();
    // Every chain step is an event (a switch-on too, which re-seeds the chain in the ground
    // state); the timeline keeps the ones that change the failure state.
    const bool changed =
        s.failure_event && s.failure_event->transition.from != s.failure_event->transition.to;
    if (changed) ++transitions;
    ulog.failure(s, autopilot.app().failure().held(), transitions);
    if (changed) {
      const double t_s = static_cast<double>(s.time_us) * 1e-6;
      r.timeline.push_back({t_s, s.failure_event->transition.to, s.failure_event->transition.mask,
                            s.failure_event->components});
      ulog.text(s.time_us,
                fmt::format("failure: state {} -> {}, failed {}", s.failure_event->transition.from,
                            s.failure_event->transition.to,
                            mask_names(s.failure_event->transition.mask)));
    }
    sensor_watch.update(s, autopilot.app().imu_vote(), ulog);
    // The estimator's height source changes (EKF2's height timeout), with ECL's messages, at the
    // tick that made them (the estimator's own stamp is its delayed horizon's).
    const fc::EkfStatus& es = autopilot.app().estimator().status();
    if (es.hgt_source_switch_count != hgt_switches) {
      hgt_switches = es.hgt_source_switch_count;
      ulog.text(s.time_us, es.gps_hgt ? "estimator: baro hgt timeout - reset to GPS"
                                      : "estimator: gps hgt timeout - reset to baro");
    }
    if (s.failsafe_event) {
      ulog.status(s.failsafe_event->time_us, s);
      // Failsafe entries and exits (fc::Failsafe): what flies, and which losses are in force.
      const fc::FailsafeEvent& e = *s.failsafe_event;
      ulog.text(e.time_us,
                fmt::format("failsafe: {} -> {}, lost{}{}{}{}", fc::to_string(e.from),
                            fc::to_string(e.to), e.causes_after == 0 ? " nothing" : "",
                            (e.causes_after & fc::failsafe_cause::kRcLoss) ? " rc" : "",
                            (e.causes_after & fc::failsafe_cause::kDataLinkLoss) ? " datalink" : "",
                            (e.causes_after & fc::failsafe_cause::kStateLoss) ? " state" : ""));
    }
    ulog.geofence(s, autopilot.app().config().geofence);
    ulog.sample(autopilot.app(), sitl::to_vehicle_state(truth, truth.in_contact), runner.now_us(),
                runner.sensors(), transitions);
    if (ticks % track_div == 0 || !running) {
      track.push_back({static_cast<double>(runner.now_us()) * 1e-6, truth.pos_ned.x(),
                       truth.pos_ned.y(), -truth.pos_ned.z(), s.failure_mask,
                       autopilot.status().mission_index});
    }
    ++ticks;
  }
  const sitl::FlightSummary& sum = runner.summary();
  r.end_reason = std::string(sitl::to_string(sum.end));
  r.duration_s = sum.duration_s;
  r.distance_m = sum.distance_m;
  r.mission_finished = sum.mission_finished;
  r.mission_index = sum.mission_index;
  r.track_points = track.size();
  if (sum.end != sitl::FlightEnd::Fault) {
    std::vector<LegSample> legs;
    legs.reserve(track.size());
    for (const TrackSample& p : track) legs.push_back({p.t_s, {p.north_m, p.east_m}, p.item});
    std::size_t first_waypoint = 0;
    while (first_waypoint < plan.mission.size() &&
           plan.mission[first_waypoint].command == fc::MissionCommand::Takeoff) {
      ++first_waypoint;
    }
    // An onset: an actuator fails that was not failed just before.
    std::vector<double> onsets;
    std::uint8_t prev = 0;
    for (const TimelineEvent& e : r.timeline) {
      if ((e.mask & static_cast<std::uint8_t>(~prev)) != 0) onsets.push_back(e.t_s);
      prev = e.mask;
    }
    const TrackMetrics m = track_metrics(legs, plan.polyline, first_waypoint, onsets);
    r.rms_xtrack_m = m.rms_xtrack_m;
    r.max_xtrack_m = m.max_xtrack_m;
    r.off_track_fraction = m.off_track_fraction;
    r.onset_deviation_m = m.onset_deviation_m;
    r.onsets = m.onsets;
  }
  if (sum.end == sitl::FlightEnd::Crash) {
    r.outcome = FlightOutcome::Crash;
    r.crash_time_s = sum.duration_s;
    r.crash_state = autopilot.app().status().failure_state;
    r.crash_mask = autopilot.app().status().failure_mask;
    ulog.text(runner.now_us(), fmt::format("crash at {:.2f} s", sum.duration_s));
  } else if (sum.end == sitl::FlightEnd::Fault) {
    r.outcome = FlightOutcome::Fault;
  } else {
    std::vector<Point2> xy;
    xy.reserve(track.size());
    for (const TrackSample& p : track) xy.push_back({p.north_m, p.east_m});
    const DtwResult d = compare_track_to_plan(xy, plan.polyline);
    r.dtw_m = d.distance_m;
    r.dtw_norm_m = d.mean_deviation_m();
    r.dtw_path_length = d.path_length;
  }
  r.detections = sensor_watch.detections();
  ulog.finish(runner.now_us());
  std::filesystem::rename(ulog_tmp, ulog_path);
  write_file_atomically(flights_dir / (r.id + ".csv"), track_csv(track));
  write_file_atomically(flights_dir / (r.id + ".json"), to_json(r).dump(1) + "\n");
  return r;
}

}  // namespace sim::experiment
