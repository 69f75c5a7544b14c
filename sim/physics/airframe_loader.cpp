// SPDX-License-Identifier: MIT
#include "sim/physics/airframe_loader.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string_view>

#include "sim/io/json_input.hpp"
#include "sim/physics/airframe_check.hpp"

namespace sim {
namespace {

using nlohmann::json;

/// Walks a JSON object, remembering the key path for messages.
class Reader {
 public:
  Reader(const json& j, std::string source, std::string path)
      : j_(j), source_(std::move(source)), path_(std::move(path)) {}

  [[noreturn]] void fail(std::string_view key, std::string_view problem) const {
    throw AirframeError(source_ + ": " + join(key) + ": " + std::string(problem));
  }

  void expect_keys(std::initializer_list<std::string_view> keys,
                   std::initializer_list<std::string_view> optional = {}) const {
    if (!j_.is_object()) fail("", "must be an object");
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      bool known = false;
      for (std::string_view k : keys) known = known || it.key() == k;
      for (std::string_view k : optional) known = known || it.key() == k;
      if (!known) fail(it.key(), "unknown key");
    }
    for (std::string_view k : keys) {
      if (!j_.contains(k)) fail(k, "missing");
    }
  }

  const json& at(std::string_view key) const { return j_.at(std::string(key)); }

  double number(std::string_view key, double lo = -1e300, double hi = 1e300) const {
    const json& v = at(key);
    if (!v.is_number()) fail(key, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(key, "must be finite");
    if (d < lo || d > hi) fail(key, "out of range [" + fmt(lo) + ", " + fmt(hi) + "]: " + fmt(d));
    return d;
  }
  double positive(std::string_view key) const {
    const double d = number(key);
    if (!(d > 0.0)) fail(key, "must be > 0, got " + fmt(d));
    return d;
  }
  std::string string(std::string_view key) const {
    const json& v = at(key);
    if (!v.is_string() || v.get<std::string>().empty()) fail(key, "must be a non-empty string");
    return v.get<std::string>();
  }
  Eigen::Vector3d vec3(std::string_view key) const {
    const json& v = at(key);
    if (!v.is_array() || v.size() != 3) fail(key, "must be an array of 3 numbers");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      if (!v[static_cast<std::size_t>(i)].is_number()) fail(key, "must be an array of 3 numbers");
      out[i] = v[static_cast<std::size_t>(i)].get<double>();
      if (!std::isfinite(out[i])) fail(key, "must be finite");
    }
    return out;
  }
  Eigen::Vector3d unit(std::string_view key) const {
    const Eigen::Vector3d v = vec3(key);
    if (std::abs(v.norm() - 1.0) > 1e-6) fail(key, "must be a unit vector");
    return v;
  }
  Reader child(std::string_view key) const { return Reader(at(key), source_, join(key)); }
  Reader element(std::size_t i) const {
    return Reader(j_[i], source_, path_ + "[" + std::to_string(i) + "]");
  }
  const json& raw() const { return j_; }

 private:
  std::string join(std::string_view key) const {
    if (key.empty()) return path_.empty() ? "(top level)" : path_;
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  static std::string fmt(double d) {
    std::string s = std::to_string(d);
    return s;
  }
  const json& j_;
  std::string source_;
  std::string path_;
};

std::optional<fc::Actuator> actuator_by_name(std::string_view name) {
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) {
    if (fc::kActuatorNames[i] == name) return static_cast<fc::Actuator>(i);
  }
  return std::nullopt;
}

SurfaceDef read_surface(const Reader& r) {
  r.expect_keys({"name",
                 "area_m2",
                 "chord_m",
                 "cp_frd_m",
                 "forward_frd",
                 "up_frd",
                 "alpha0_rad",
                 "cla",
                 "alpha_stall_rad",
                 "cla_stall",
                 "cd0",
                 "cda",
                 "cda_stall",
                 "cm0",
                 "cma",
                 "plate_cl_factor",
                 "cl_delta",
                 "cd_delta",
                 "cm_delta",
                 "actuator",
                 "actuator_sign"});
  SurfaceDef s;
  s.name = r.string("name");
  s.area_m2 = r.positive("area_m2");
  s.chord_m = r.positive("chord_m");
  s.cp_frd = r.vec3("cp_frd_m");
  s.forward_frd = r.unit("forward_frd");
  s.up_frd = r.unit("up_frd");
  if (std::abs(s.forward_frd.dot(s.up_frd)) > 1e-6)
    r.fail("up_frd", "must be perpendicular to forward_frd");
  s.alpha0_rad = r.number("alpha0_rad", -std::numbers::pi / 2, std::numbers::pi / 2);
  s.cla = r.number("cla", 0.0, 20.0);
  s.alpha_stall_rad = r.number("alpha_stall_rad", 0.01, std::numbers::pi / 2);
  s.cla_stall = r.number("cla_stall");
  s.cd0 = r.number("cd0", 0.0, 2.0);
  s.cda = r.number("cda", 0.0, 20.0);
  s.cda_stall = r.number("cda_stall");
  s.cm0 = r.number("cm0");
  s.cma = r.number("cma");
  s.plate_cl_factor = r.number("plate_cl_factor", 0.0, 2.0);
  s.cl_delta = r.number("cl_delta");
  s.cd_delta = r.number("cd_delta", 0.0, 10.0);
  s.cm_delta = r.number("cm_delta");
  const json& act = r.at("actuator");
  if (act.is_null()) {
    s.actuator = std::nullopt;
  } else if (!act.is_string() || !(s.actuator = actuator_by_name(act.get<std::string>())) ||
             *s.actuator == fc::Actuator::Thr) {
    r.fail("actuator", "must be null or one of AIL_L, AIL_R, ELE, RUD");
  }
  s.actuator_sign = r.number("actuator_sign");
  if (s.actuator_sign != 1.0 && s.actuator_sign != -1.0) r.fail("actuator_sign", "must be 1 or -1");
  return s;
}

json vec_json(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

}  // namespace

Airframe airframe_from_json(const json& j, const std::string& source) {
  const Reader r(j, source, "");
  r.expect_keys({"name", "mass_kg", "inertia_kg_m2", "surfaces", "servos", "propeller", "contact"});
  Airframe a;
  a.name = r.string("name");
  a.mass_kg = r.positive("mass_kg");

  const Reader in = r.child("inertia_kg_m2");
  in.expect_keys({"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
  a.ixx = in.positive("ixx");
  a.iyy = in.positive("iyy");
  a.izz = in.positive("izz");
  a.ixy = in.number("ixy");
  a.ixz = in.number("ixz");
  a.iyz = in.number("iyz");
  Eigen::Matrix3d inertia;
  inertia << a.ixx, a.ixy, a.ixz, a.ixy, a.iyy, a.iyz, a.ixz, a.iyz, a.izz;
  if (inertia.llt().info() != Eigen::Success)
    in.fail("", "inertia tensor must be positive definite");

  const json& surfaces = r.at("surfaces");
  if (!surfaces.is_array() || surfaces.empty()) r.fail("surfaces", "must be a non-empty array");
  const Reader sr = r.child("surfaces");
  for (std::size_t i = 0; i < surfaces.size(); ++i)
    a.surfaces.push_back(read_surface(sr.element(i)));

  const Reader servos = r.child("servos");
  servos.expect_keys({"AIL_L", "AIL_R", "ELE", "RUD"});
  for (std::string_view name : {"AIL_L", "AIL_R", "ELE", "RUD"}) {
    const Reader s = servos.child(name);
    s.expect_keys({"limit_rad", "rate_rad_s"});
    ServoDef& d = a.servos[fc::index_of(*actuator_by_name(name))];
    d.limit_rad = s.number("limit_rad", 0.001, std::numbers::pi / 2);
    d.rate_rad_s = s.positive("rate_rad_s");
  }

  const Reader p = r.child("propeller");
  p.expect_keys({"position_frd_m", "axis_frd", "thrust_coeff", "max_rate_rad_s",
                 "zero_thrust_speed_m_s", "tau_up_s", "tau_down_s", "moment_coeff"});
  a.propeller.position_frd = p.vec3("position_frd_m");
  a.propeller.axis_frd = p.unit("axis_frd");
  a.propeller.thrust_coeff = p.number("thrust_coeff", 0.0, 1.0);
  a.propeller.max_rate_rad_s = p.positive("max_rate_rad_s");
  a.propeller.zero_thrust_speed_m_s = p.positive("zero_thrust_speed_m_s");
  a.propeller.tau_up_s = p.positive("tau_up_s");
  a.propeller.tau_down_s = p.positive("tau_down_s");
  a.propeller.moment_coeff = p.number("moment_coeff", -1.0, 1.0);

  const Reader c = r.child("contact");
  // The landing bounds are optional (files written before them keep the defaults).
  c.expect_keys({"box_size_m", "box_offset_frd_m", "friction", "crash_speed_m_s", "crash_tilt_rad"},
                {"crash_sink_rate_m_s", "crash_ground_speed_m_s", "crash_bank_rad"});
  if (c.raw().contains("crash_sink_rate_m_s"))
    a.contact.crash_sink_rate_m_s = c.positive("crash_sink_rate_m_s");
  if (c.raw().contains("crash_ground_speed_m_s"))
    a.contact.crash_ground_speed_m_s = c.positive("crash_ground_speed_m_s");
  if (c.raw().contains("crash_bank_rad"))
    a.contact.crash_bank_rad = c.number("crash_bank_rad", 0.0, std::numbers::pi);
  a.contact.box_size_m = c.vec3("box_size_m");
  if (!(a.contact.box_size_m.minCoeff() > 0.0)) c.fail("box_size_m", "every size must be > 0");
  a.contact.box_offset_frd = c.vec3("box_offset_frd_m");
  a.contact.friction = c.number("friction", 0.0, 10.0);
  a.contact.crash_speed_m_s = c.positive("crash_speed_m_s");
  a.contact.crash_tilt_rad = c.number("crash_tilt_rad", 0.0, std::numbers::pi);
  // The physical ranges (the same check AircraftModel makes), under the file's key names.
  if (const std::optional<AirframeProblem> bad = check_airframe(a)) r.fail(bad->key, bad->problem);
  return a;
}

Airframe load_airframe(const std::filesystem::path& file) {
  json j;
  try {
    j = io::load_json_file(file);
  } catch (const io::InputError& e) {
    throw AirframeError(e.what());
  }
  return airframe_from_json(j, file.string());
}

json airframe_to_json(const Airframe& a) {
  json j;
  j["name"] = a.name;
  j["mass_kg"] = a.mass_kg;
  j["inertia_kg_m2"] = {{"ixx", a.ixx}, {"iyy", a.iyy}, {"izz", a.izz},
                        {"ixy", a.ixy}, {"ixz", a.ixz}, {"iyz", a.iyz}};
  j["surfaces"] = json::array();
  for (const SurfaceDef& s : a.surfaces) {
    json js;
    js["name"] = s.name;
    js["area_m2"] = s.area_m2;
    js["chord_m"] = s.chord_m;
    js["cp_frd_m"] = vec_json(s.cp_frd);
    js["forward_frd"] = vec_json(s.forward_frd);
    js["up_frd"] = vec_json(s.up_frd);
    js["alpha0_rad"] = s.alpha0_rad;
    js["cla"] = s.cla;
    js["alpha_stall_rad"] = s.alpha_stall_rad;
    js["cla_stall"] = s.cla_stall;
    js["cd0"] = s.cd0;
    js["cda"] = s.cda;
    js["cda_stall"] = s.cda_stall;
    js["cm0"] = s.cm0;
    js["cma"] = s.cma;
    js["plate_cl_factor"] = s.plate_cl_factor;
    js["cl_delta"] = s.cl_delta;
    js["cd_delta"] = s.cd_delta;
    js["cm_delta"] = s.cm_delta;
    js["actuator"] = s.actuator ? json(std::string(fc::kActuatorNames[fc::index_of(*s.actuator)]))
                                : json(nullptr);
    js["actuator_sign"] = s.actuator_sign;
    j["surfaces"].push_back(js);
  }
  for (fc::Actuator act :
       {fc::Actuator::AilL, fc::Actuator::AilR, fc::Actuator::Ele, fc::Actuator::Rud}) {
    const ServoDef& s = a.servos[fc::index_of(act)];
    j["servos"][std::string(fc::kActuatorNames[fc::index_of(act)])] = {
        {"limit_rad", s.limit_rad}, {"rate_rad_s", s.rate_rad_s}};
  }
  const PropellerDef& p = a.propeller;
  j["propeller"] = {{"position_frd_m", vec_json(p.position_frd)},
                    {"axis_frd", vec_json(p.axis_frd)},
                    {"thrust_coeff", p.thrust_coeff},
                    {"max_rate_rad_s", p.max_rate_rad_s},
                    {"zero_thrust_speed_m_s", p.zero_thrust_speed_m_s},
                    {"tau_up_s", p.tau_up_s},
                    {"tau_down_s", p.tau_down_s},
                    {"moment_coeff", p.moment_coeff}};
  const ContactDef& c = a.contact;
  j["contact"] = {{"box_size_m", vec_json(c.box_size_m)},
                  {"box_offset_frd_m", vec_json(c.box_offset_frd)},
                  {"friction", c.friction},
                  {"crash_speed_m_s", c.crash_speed_m_s},
                  {"crash_tilt_rad", c.crash_tilt_rad},
                  {"crash_sink_rate_m_s", c.crash_sink_rate_m_s},
                  {"crash_ground_speed_m_s", c.crash_ground_speed_m_s},
                  {"crash_bank_rad", c.crash_bank_rad}};
  return j;
}

}  // namespace sim
