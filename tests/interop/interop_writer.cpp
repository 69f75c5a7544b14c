// SPDX-License-Identifier: MIT
// Writes sample MAVLink frames and a sample ULog with known field values, and decodes frames made
// by node-mavlink, for the independent-reader checks (check_mavlink.cjs, check_ulog.cjs).
//
//   interop_writer mavlink-write <out.bin>   every message we send, once, with the values below
//   interop_writer mavlink-read <in.bin>     decode frames with our parser, one line per message
//   interop_writer ulog-write <out.ulg>      a flight log with every topic we log
//
// The values here are restated by hand in the node scripts; change both together.
#include <array>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "shared/mavlink/frame_encoder.hpp"
#include "shared/mavlink/message_catalog.hpp"
#include "shared/mavlink/parser.hpp"
#include "shared/mavlink/set_message_interval.hpp"
#include "shared/params/param_def.hpp"
#include "shared/params/param_store.hpp"
#include "shared/ulog/flight_log.hpp"
#include "sim/io/ulog_file_sink.hpp"

namespace {

namespace mav = fc::mavlink;
namespace ul = fc::ulog;

constexpr std::uint64_t kTimeUs = 1234567890123ULL;  // > 2^32: exercises the upper word

int write_mavlink(const std::string& path) {
  std::vector<std::uint8_t> out;
  mav::FrameEncoder enc{mav::LinkAddress{1, 1}};
  auto add = [&](const auto& msg) {
    std::array<std::uint8_t, mav::kMaxFrameLength> buf{};
    const std::size_t n = enc.encode(msg, buf);
    out.insert(out.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    return n != 0;
  };

  mav::Heartbeat hb;
  hb.custom_mode = (4U << 16) | (4U << 24);  // PX4 AUTO.MISSION
  hb.type = static_cast<std::uint8_t>(mav::MavType::FixedWing);
  hb.autopilot = static_cast<std::uint8_t>(mav::MavAutopilot::Px4);
  hb.base_mode = mav::mode_flag::kSafetyArmed | mav::mode_flag::kHilEnabled |
                 mav::mode_flag::kCustomModeEnabled;
  hb.system_status = static_cast<std::uint8_t>(mav::MavState::Active);

  mav::HilSensor s;
  s.time_usec = kTimeUs;
  s.xacc = 0.125F;
  s.yacc = -0.75F;
  s.zacc = -9.80665F;
  s.xgyro = 0.01F;
  s.ygyro = -0.02F;
  s.zgyro = 0.03F;
  s.xmag = 0.21F;
  s.ymag = 0.0F;
  s.zmag = 0.42F;
  s.abs_pressure = 1013.25F;
  s.diff_pressure = 0.5F;
  s.pressure_alt = 488.5F;
  s.temperature = 21.5F;
  s.fields_updated = mav::kHilSensorAllFields;

  mav::HilGps g;
  g.time_usec = kTimeUs;
  g.lat = 473977418;
  g.lon = 85455939;
  g.alt = 488000;
  g.eph = 30;
  g.epv = 40;
  g.vel = 1500;
  g.vn = 1400;
  g.ve = -500;
  g.vd = -20;
  g.cog = 34000;
  g.fix_type = 3;
  g.satellites_visible = 10;

  mav::HilStateQuaternion q;
  q.time_usec = kTimeUs;
  q.attitude_quaternion = {0.9238795F, 0.0F, 0.0F, 0.3826834F};
  q.rollspeed = 0.1F;
  q.pitchspeed = -0.2F;
  q.yawspeed = 0.3F;
  q.lat = 473977418;
  q.lon = 85455939;
  q.alt = 488000;
  q.vx = 1400;
  q.vy = -500;
  q.vz = -20;
  q.ind_airspeed = 1450;
  q.true_airspeed = 1500;
  q.xacc = 10;
  q.yacc = -20;
  q.zacc = -1000;

  mav::HilRcInputsRaw hrc;
  hrc.time_usec = kTimeUs;
  for (std::size_t i = 0; i < hrc.chan_raw.size(); ++i)
    hrc.chan_raw[i] = static_cast<std::uint16_t>(1000 + 50 * i);
  hrc.rssi = 200;

  mav::RcChannels rc;
  rc.time_boot_ms = 123456;
  rc.chan_raw.fill(1500);
  rc.chan_raw[7] = 2000;  // failure switch on channel 8
  rc.chancount = 18;
  rc.rssi = 255;

  mav::HilActuatorControls act;
  act.time_usec = kTimeUs;
  act.flags = 1;
  act.controls[0] = 0.25F;
  act.controls[1] = -0.25F;
  act.controls[2] = 0.5F;
  act.controls[3] = 0.75F;
  act.controls[4] = -1.0F;
  act.mode = mav::mode_flag::kSafetyArmed | mav::mode_flag::kCustomModeEnabled;

  const mav::CommandLong interval =
      mav::SetMessageInterval{mav::HilStateQuaternion::kId, 5000, 1, 1}.to_command();

  mav::CommandAck ack;  // extensions zero: trimmed to two bytes on the wire
  ack.command = mav::mav_cmd::kSetMessageInterval;
  ack.result = static_cast<std::uint8_t>(mav::MavResult::Accepted);

  mav::Statustext st;
  st.severity = static_cast<std::uint8_t>(mav::MavSeverity::Warning);
  st.text = mav::to_char_field<mav::Statustext::kTextLength>("failure: AIL_L stuck at 0.25");
  mav::Statustext full;  // exactly 50 characters: no terminating NUL on the wire
  full.severity = static_cast<std::uint8_t>(mav::MavSeverity::Info);
  full.text = mav::to_char_field<mav::Statustext::kTextLength>(
      "0123456789abcdefghijABCDEFGHIJ0123456789abcdefghij");
  full.id = 7;
  full.chunk_seq = 1;

  mav::NamedValueFloat nv;
  nv.time_boot_ms = 1000;
  nv.value = 3.14159F;
  nv.name = mav::to_char_field<mav::NamedValueFloat::kNameLength>("rcac_z_0");

  const bool ok = add(hb) && add(s) && add(g) && add(q) && add(hrc) && add(rc) && add(act) &&
                  add(interval) && add(ack) && add(st) && add(full) && add(nv);
  if (!ok) {
    std::fprintf(stderr, "interop_writer: encoding failed\n");
    return 1;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr || std::fwrite(out.data(), 1, out.size(), f) != out.size() ||
      std::fclose(f) != 0) {
    std::fprintf(stderr, "interop_writer: cannot write '%s'\n", path.c_str());
    return 1;
  }
  return 0;
}

// One line per decoded message: "NAME field=value ...", floats with 9 significant digits (exact
// for float32 round trips).
void print_frame(const mav::Frame& fr) {
  std::printf("#%u v%u seq=%u sys=%u comp=%u len=%u ", static_cast<unsigned>(fr.msgid), fr.version,
              fr.seq, fr.source.system_id, fr.source.component_id, fr.payload_length);
  if (auto m = mav::decode<mav::HilActuatorControls>(fr)) {
    std::printf("HIL_ACTUATOR_CONTROLS time_usec=%" PRIu64 " flags=%" PRIu64 " mode=%u controls=",
                m->time_usec, m->flags, m->mode);
    for (float c : m->controls) std::printf("%.9g,", static_cast<double>(c));
  } else if (auto h = mav::decode<mav::Heartbeat>(fr)) {
    std::printf(
        "HEARTBEAT custom_mode=%u type=%u autopilot=%u base_mode=%u system_status=%u "
        "mavlink_version=%u",
        h->custom_mode, h->type, h->autopilot, h->base_mode, h->system_status, h->mavlink_version);
  } else if (auto c = mav::decode<mav::CommandLong>(fr)) {
    std::printf(
        "COMMAND_LONG command=%u target_system=%u target_component=%u confirmation=%u params=",
        c->command, c->target_system, c->target_component, c->confirmation);
    for (float p : c->param) std::printf("%.9g,", static_cast<double>(p));
    if (auto smi = mav::SetMessageInterval::from_command(*c)) {
      std::printf(" set_message_interval=%u,%d", smi->message_id, smi->interval_us);
    }
  } else if (auto a = mav::decode<mav::CommandAck>(fr)) {
    std::printf(
        "COMMAND_ACK command=%u result=%u progress=%u result_param2=%d target_system=%u "
        "target_component=%u",
        a->command, a->result, a->progress, a->result_param2, a->target_system,
        a->target_component);
  } else if (auto s = mav::decode<mav::HilSensor>(fr)) {
    std::printf("HIL_SENSOR time_usec=%" PRIu64
                " zacc=%.9g abs_pressure=%.9g fields_updated=%u id=%u",
                s->time_usec, static_cast<double>(s->zacc), static_cast<double>(s->abs_pressure),
                s->fields_updated, s->id);
  } else if (auto t = mav::decode<mav::Statustext>(fr)) {
    const std::string_view text = mav::char_field_view(t->text);
    std::printf("STATUSTEXT severity=%u text=%.*s", t->severity, static_cast<int>(text.size()),
                text.data());
  } else {
    std::printf("OTHER");
  }
  std::printf("\n");
}

int read_mavlink(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    std::fprintf(stderr, "interop_writer: cannot open '%s'\n", path.c_str());
    return 1;
  }
  mav::Parser parser;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) {
    for (const mav::Frame* fr = parser.push(static_cast<std::uint8_t>(c)); fr != nullptr;
         fr = parser.poll()) {
      print_frame(*fr);
    }
  }
  std::fclose(f);
  const mav::ParserStats& st = parser.stats();
  std::printf("STATS bytes=%u frames=%u garbage=%u crc_errors=%u bad_length=%u unknown=%u\n",
              st.bytes, st.frames, st.garbage_bytes, st.crc_errors, st.bad_length,
              st.unknown_msgid);
  return 0;
}

// Parameters logged as 'P' messages: one float, one integer.
constexpr std::array<fc::ParamDef, 2> kParams{{
    {"FW_RR_P", fc::ParamType::Float, 0.05F, 0.005F, 1.0F, "", "roll rate P"},
    {"FW_ARSP_MODE", fc::ParamType::Int32, 0.0F, 0.0F, 2.0F, "", "airspeed mode"},
}};
static_assert(fc::param_table_valid(kParams));

int write_ulog(const std::string& path) {
  fc::ParamStore params{kParams};
  if (params.set("FW_RR_P", 0.125F) != fc::ParamError::None ||
      params.set("FW_ARSP_MODE", 1.0F) != fc::ParamError::None) {
    std::fprintf(stderr, "interop_writer: parameter set failed\n");
    return 1;
  }
  auto check = [](ul::WriteError e, const char* what) {
    if (e != ul::WriteError::None) {
      std::fprintf(stderr, "interop_writer: %s: %.*s\n", what,
                   static_cast<int>(ul::to_string(e).size()), ul::to_string(e).data());
      return false;
    }
    return true;
  };
  try {
    sim::io::UlogFileSink file{path};
    ul::FlightLog log{file.sink()};
    ul::FlightLogInfo info;
    info.ver_sw = "interop";
    info.sys_uuid = "0123456789abcdef";
    info.time_ref_utc = -3600;
    info.rcac_channels = 2;
    if (!check(log.begin(1000, info, &params), "begin")) return 1;

    // Sample k (k = 0..9) at t = 1000 + 4000 k us; every value is k-dependent and exact in float.
    for (std::uint32_t k = 0; k < 10; ++k) {
      const std::uint64_t t = 1000 + 4000ULL * k;
      const float fk = static_cast<float>(k);
      ul::VehicleAttitude att;
      att.timestamp = t;
      att.q = {0.5F, 0.5F, -0.5F, 0.5F};
      ul::VehicleAngularVelocity av;
      av.timestamp = t;
      av.timestamp_sample = t - 500;
      av.xyz = {0.5F * fk, -0.25F * fk, 0.125F};
      ul::VehicleAttitudeSetpoint sp;
      sp.timestamp = t;
      sp.roll_body = 0.25F;
      sp.pitch_body = 0.0625F * fk;
      sp.yaw_body = -1.5F;
      sp.yaw_sp_move_rate = 0.0F;
      sp.q_d = {1.0F, 0.0F, 0.0F, 0.0F};
      sp.q_d_valid = k % 2 == 0;
      sp.thrust_body = {0.5F, 0.0F, 0.0F};
      sp.roll_reset_integral = k == 0;
      sp.pitch_reset_integral = k == 0;
      sp.yaw_reset_integral = k == 1;
      ul::VehicleRatesSetpoint rsp;
      rsp.timestamp = t;
      rsp.roll = 0.25F * fk;
      rsp.pitch = -0.5F;
      rsp.yaw = 0.0625F;
      rsp.thrust_body = {0.75F, 0.0F, 0.0F};
      ul::VehicleLocalPosition pos;
      pos.timestamp = t;
      pos.ref_timestamp = 1000;
      pos.ref_lat = 42.359623;
      pos.ref_lon = -71.089067;
      pos.ref_alt = 50.0F;
      pos.x = 10.0F * fk;
      pos.y = -2.0F * fk;
      pos.z = -100.0F;
      pos.vx = 15.0F;
      pos.vy = -0.5F;
      pos.vz = 0.25F;
      pos.yaw = 1.5F;
      pos.xy_valid = pos.z_valid = pos.v_xy_valid = pos.v_z_valid = true;
      pos.xy_global = true;
      pos.z_global = false;
      ul::VehicleGlobalPosition gp;
      gp.timestamp = t;
      gp.lat = 42.359623 + 1e-6 * k;
      gp.lon = -71.089067;
      gp.alt = 150.0F;
      gp.vel_n = 15.0F;
      gp.vel_e = -0.5F;
      gp.vel_d = 0.25F;
      gp.yaw = 1.5F;
      ul::VehicleGpsPosition gps;
      gps.timestamp = t;
      gps.lat = 423596230 + static_cast<std::int32_t>(k);
      gps.lon = -710890670;
      gps.alt = 150000;
      gps.s_variance_m_s = 0.125F;
      gps.eph = 0.5F;
      gps.epv = 0.75F;
      gps.vel_m_s = 15.0F;
      gps.vel_n_m_s = 15.0F;
      gps.vel_e_m_s = -0.5F;
      gps.vel_d_m_s = 0.25F;
      gps.cog_rad = -0.03125F;
      gps.fix_type = 3;
      gps.vel_ned_valid = true;
      gps.satellites_used = 10;
      ul::VehicleStatus st;
      st.timestamp = t;
      st.nav_state = k < 5 ? ul::VehicleStatus::kNavAutoMission : ul::VehicleStatus::kNavAutoRtl;
      st.failsafe = k >= 5;
      st.data_link_lost = k >= 5;
      ul::Airspeed as;
      as.timestamp = t;
      as.indicated_airspeed_m_s = 14.5F;
      as.true_airspeed_m_s = 15.0F;
      as.air_temperature_celsius = 15.0F;
      as.confidence = 1.0F;
      ul::SensorCombined imu;
      imu.timestamp = t;
      imu.gyro_rad = {0.5F * fk, 0.0F, -0.25F};
      imu.gyro_integral_dt = 4000;
      imu.accelerometer_timestamp_relative = -2;
      imu.accelerometer_m_s2 = {0.5F, -0.25F, -9.75F};
      imu.accelerometer_integral_dt = 4000;
      ul::ActuatorOutputs pwm;
      pwm.timestamp = t;
      pwm.noutputs = 8;
      pwm.output = {1500.0F + 10.0F * fk,
                    1500.0F,
                    1250.0F,
                    1000.0F + 100.0F * fk,
                    1750.0F,
                    1500.0F,
                    1500.0F,
                    1500.0F};
      ul::ActuatorNormalised norm;
      norm.timestamp = t;
      norm.commanded = {0.125F * fk, -0.125F * fk, 0.25F, 0.75F, -0.5F};
      norm.applied = norm.commanded;
      norm.applied[0] = 0.0F;  // AIL_L held at 0 by the injector
      bool ok = check(log.log(att), "vehicle_attitude") &&
                check(log.log(av), "vehicle_angular_velocity") &&
                check(log.log(sp), "vehicle_attitude_setpoint") &&
                check(log.log(rsp), "vehicle_rates_setpoint") &&
                check(log.log(pos), "vehicle_local_position") &&
                check(log.log(gp), "vehicle_global_position") &&
                check(log.log(gps), "vehicle_gps_position") &&
                check(log.log(st), "vehicle_status") && check(log.log(as), "airspeed") &&
                check(log.log(imu), "sensor_combined") && check(log.log(pwm), "actuator_outputs") &&
                check(log.log(norm), "actuator_normalised");
      ul::EstimatorStatus es;
      es.timestamp = t;
      for (std::size_t i = 0; i < es.states.size(); ++i) {
        es.states[i] = 0.25F * static_cast<float>(i) + fk;
        es.covariances[i] = 0.0625F * static_cast<float>(i);
      }
      es.control_mode_flags = (1U << 0) | (1U << 1) | (1U << 17) | (k >= 5 ? 1U << 2 : 0U);
      es.mag_test_ratio = 0.125F * fk;
      es.vel_test_ratio = 0.5F;
      es.pos_test_ratio = 0.25F;
      es.hgt_test_ratio = 1.5F;
      es.tas_test_ratio = 0.75F;
      es.filter_fault_flags = k == 7 ? std::uint16_t{1U << 15} : std::uint16_t{0};
      es.innovation_check_flags = static_cast<std::uint16_t>(k);
      ok = ok && check(log.log(es), "estimator_status");
      // failure_state: one sample per change, as the experiment logs it.
      if (ok && (k == 0 || k == 5)) {
        ul::FailureState fs;
        fs.timestamp = t;
        fs.transitions = k / 5;
        fs.state_index = static_cast<std::uint8_t>(k / 5);
        fs.failed_mask = k >= 5 ? fc::bit_of(fc::Actuator::AilL) : std::uint8_t{0};
        fs.failed_components = fs.failed_mask;  // the actuators are the low bits of the components
        fs.held_value = {0.0F, 0.0F, 0.0F, 0.0F, 0.0F};
        ok = check(log.log(fs), "failure_state");
      }
      for (std::uint8_t c = 0; c < 2 && ok; ++c) {
        ul::RcacStatus r;
        r.timestamp = t;
        r.channel = c;
        r.z = 0.5F * fk + static_cast<float>(c);
        r.u = -0.25F * fk;
        r.rho = {1.0F, 2.0F, 3.0F, 4.0F * static_cast<float>(c)};
        r.trace_p = 100.0F - fk;
        r.resets = k;
        ok = check(log.log(r), "rcac_status");
      }
      // geofence_result: the first check, then one sample per change (violated from sample 6).
      if (ok && (k == 0 || k == 6)) {
        ul::GeofenceResult g;
        g.timestamp = t;
        g.geofence_violated = k == 6;
        g.geofence_action = 1;  // warn
        g.home_required = true;
        ok = check(log.log(g), "geofence_result");
      }
      if (!ok) return 1;
      if (k == 6 && !check(log.log_text(ul::LogLevel::Warning, t,
                                        "Geofence violated (breach 1, GF_ACTION 1)"),
                           "log text"))
        return 1;
      if (k == 5 &&
          !check(log.log_text(ul::LogLevel::Warning, t, "failure: AIL_L stuck at 0"), "log text"))
        return 1;
    }
    file.close();
  } catch (const sim::io::OutputError& e) {
    std::fprintf(stderr, "interop_writer: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: interop_writer mavlink-write|mavlink-read|ulog-write <file>\n");
    return 2;
  }
  const std::string_view mode = argv[1];
  if (mode == "mavlink-write") return write_mavlink(argv[2]);
  if (mode == "mavlink-read") return read_mavlink(argv[2]);
  if (mode == "ulog-write") return write_ulog(argv[2]);
  std::fprintf(
      stderr,
      "interop_writer: unknown mode '%s' (expected mavlink-write, mavlink-read or ulog-write)\n",
      argv[1]);
  return 2;
}
