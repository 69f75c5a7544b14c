// SPDX-License-Identifier: MIT
#include "sim/sitl/csv_log_writer.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <iterator>
#include <stdexcept>

namespace sim::sitl {
namespace {

constexpr const char* kHeader =
    "time_s,pos_n_m,pos_e_m,pos_d_m,vel_n_m_s,vel_e_m_s,vel_d_m_s,q_w,q_x,q_y,q_z,"
    "roll_deg,pitch_deg,yaw_deg,p_rad_s,q_rad_s,r_rad_s,acc_x_m_s2,acc_y_m_s2,acc_z_m_s2,"
    "tas_m_s,ias_m_s,alpha_deg,beta_deg,thrust_n,wind_n_m_s,wind_e_m_s,wind_d_m_s,"
    "cmd_ail_l,cmd_ail_r,cmd_ele,cmd_thr,cmd_rud,ail_l_rad,ail_r_rad,ele_rad,rotor,rud_rad,"
    "gyro_x,gyro_y,gyro_z,accel_x,accel_y,accel_z,mag_x,mag_y,mag_z,baro_alt_m,diff_press_pa,"
    "gps_n_m,gps_e_m,gps_d_m,gps_vn_m_s,gps_ve_m_s,gps_vd_m_s,fail_switch,fail_mask,mission_"
    "index\n";

constexpr double kDeg = 57.29577951308232;

}  // namespace

CsvLogWriter::CsvLogWriter(const std::filesystem::path& path) : file_(path) {
  file_.write(std::string_view(kHeader));
}

void CsvLogWriter::write(const LogRow& r) {
  const TruthState& t = *r.truth;
  const SensorSample& s = *r.sensors;
  const Eigen::Matrix3d m = t.q_nb.toRotationMatrix();
  const double roll = std::atan2(m(2, 1), m(2, 2));
  const double pitch = std::asin(std::clamp(-m(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(m(1, 0), m(0, 0));
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},",
                 static_cast<double>(t.time_us) * 1e-6, t.pos_ned.x(), t.pos_ned.y(), t.pos_ned.z(),
                 t.vel_ned.x(), t.vel_ned.y(), t.vel_ned.z());
  fmt::format_to(out, "{:.5f},{:.5f},{:.5f},{:.5f},{:.2f},{:.2f},{:.2f},{:.4f},{:.4f},{:.4f},",
                 t.q_nb.w(), t.q_nb.x(), t.q_nb.y(), t.q_nb.z(), roll * kDeg, pitch * kDeg,
                 yaw * kDeg, t.rates_frd.x(), t.rates_frd.y(), t.rates_frd.z());
  fmt::format_to(out,
                 "{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.2f},{:.2f},{:.3f},{:.3f},{:.3f},{:.3f},",
                 t.accel_frd.x(), t.accel_frd.y(), t.accel_frd.z(), t.airspeed_tas, t.airspeed_ias,
                 t.alpha_rad * kDeg, t.beta_rad * kDeg, t.thrust_n, t.wind_ned.x(), t.wind_ned.y(),
                 t.wind_ned.z());
  for (float c : r.commands.value) fmt::format_to(out, "{:.4f},", static_cast<double>(c));
  for (double a : r.actuator_state) fmt::format_to(out, "{:.4f},", a);
  fmt::format_to(out,
                 "{:.5f},{:.5f},{:.5f},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.3f},{:.3f},",
                 s.gyro_frd.x(), s.gyro_frd.y(), s.gyro_frd.z(), s.accel_frd.x(), s.accel_frd.y(),
                 s.accel_frd.z(), s.mag_frd.x(), s.mag_frd.y(), s.mag_frd.z(), s.baro_alt_m,
                 s.diff_pressure_pa);
  fmt::format_to(out, "{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{:d},{:d},{:d}\n",
                 s.gps_pos_ned.x(), s.gps_pos_ned.y(), s.gps_pos_ned.z(), s.gps_vel_ned.x(),
                 s.gps_vel_ned.y(), s.gps_vel_ned.z(), r.failure_switch ? 1 : 0, r.failure_mask,
                 r.mission_index);
  file_.write(std::string_view(b.data(), b.size()));
  ++rows_;
}

}  // namespace sim::sitl
