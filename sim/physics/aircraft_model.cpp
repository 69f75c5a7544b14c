// SPDX-License-Identifier: MIT
#include "sim/physics/aircraft_model.hpp"

#include <cmath>
#include <stdexcept>

#include "shared/core/fast_atan2.hpp"
#include "sim/physics/aero_surface.hpp"
#include "sim/physics/airframe_check.hpp"
#include "sim/physics/atmosphere.hpp"
#include "sim/physics/ode_frame.hpp"

namespace sim {
namespace {

constexpr int kMaxContacts = 4;
constexpr double kAirborneHeightM = 1.0;  // above this once, a later touch is a landing or crash

void ensure_ode_initialised() {
  static const bool initialised = [] {
    dInitODE2(0);
    return true;
  }();
  (void)initialised;
}

/// The airframe, or std::invalid_argument before ODE sees it (ODE aborts on masses it cannot use).
const Airframe& checked(const Airframe& a) {
  if (const std::optional<AirframeProblem> bad = check_airframe(a)) {
    throw std::invalid_argument("airframe '" + a.name + "': " + bad->key + ": " + bad->problem);
  }
  return a;
}

}  // namespace

AircraftModel::AircraftModel(const Airframe& airframe, double home_alt_msl_m)
    : airframe_(checked(airframe)),
      home_alt_msl_m_(home_alt_msl_m),
      propeller_(airframe.propeller) {
  if (!std::isfinite(home_alt_msl_m)) throw std::invalid_argument("home altitude must be finite");
  ensure_ode_initialised();
  world_ = dWorldCreate();
  // Per-step set-up, through ODE's own API. Without an implementation of its own, a world looks
  // the default one up (a virtual call) on each of the ~10 threading calls of every dWorldStep;
  // given ODE's self-threaded implementation explicitly it does not, and the stepping is the same
  // (all on this thread, in the same order). One island of one body: one stepping thread.
  // Measured on one body (callgrind, fwsim bench-sim's floor): 3,865 -> 3,799 instructions a step;
  // a working-memory reservation policy or memory manager changes nothing per step (the arenas
  // are only reallocated when they grow), and dWorldQuickStep costs the same (3,859).
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  dWorldSetStepIslandsProcessingMaxThreadCount(world_, 1);
  dWorldSetGravity(world_, 0.0, 0.0, -Atmosphere::kGravity);  // NWU: z up
  dWorldSetLinearDamping(world_, 0.0);                        // aerodynamics provides all damping
  dWorldSetAngularDamping(world_, 0.0);
  dWorldSetContactSurfaceLayer(world_, 0.001);
  dWorldSetContactMaxCorrectingVel(world_, 1.0);
  space_ = dSimpleSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  ground_ = dCreatePlane(space_, 0.0, 0.0, 1.0, 0.0);

  body_ = dBodyCreate(world_);
  dMass m;
  ode_frame::set_mass_frd(&m, airframe_.mass_kg, airframe_.ixx, airframe_.iyy, airframe_.izz,
                          airframe_.ixy, airframe_.ixz, airframe_.iyz);
  dBodySetMass(body_, &m);
  dBodySetFiniteRotationMode(body_, 1);
  dBodySetGyroscopicMode(body_, 1);
  dBodySetAutoDisableFlag(body_, 0);
  ode_ = {dBodyGetPosition(body_), dBodyGetQuaternion(body_), dBodyGetRotation(body_),
          dBodyGetLinearVel(body_), dBodyGetAngularVel(body_)};

  const Eigen::Vector3d& size = airframe_.contact.box_size_m;
  box_ = dCreateBox(space_, size.x(), size.y(), size.z());
  attach_box(true);
  contact_radius_m_ = airframe_.contact.box_offset_frd.norm() + 0.5 * size.norm() + 0.05;

  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) servos_[i] = Servo(airframe_.servos[i]);
  for (std::size_t i = 0; i < airframe_.surfaces.size(); ++i) {
    const SurfaceDef& d = airframe_.surfaces[i];
    SurfaceTerms& t = surfaces_[i];
    t.forward = d.forward_frd;
    t.up = d.up_frd;
    t.span = d.forward_frd.cross(d.up_frd);
    t.cp_x_forward = d.cp_frd.cross(d.forward_frd);
    t.cp_x_up = d.cp_frd.cross(d.up_frd);
    t.servo = d.actuator ? fc::index_of(*d.actuator) : 0;
    t.flap_sign = d.actuator ? d.actuator_sign : 0.0;
  }
  prop_arm_ = airframe_.propeller.position_frd.cross(airframe_.propeller.axis_frd);
  reset(InitialState{});
}

AircraftModel::~AircraftModel() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // destroys the geoms in it
  dWorldDestroy(world_);
  dThreadingFreeImplementation(threading_);  // after the world, which holds its call waits
}

double AircraftModel::rest_height_m() const {
  return airframe_.contact.box_offset_frd.z() + 0.5 * airframe_.contact.box_size_m.z();
}

void AircraftModel::reset(const InitialState& s) {
  bool finite = s.pos_ned.allFinite() && s.q_nb.coeffs().allFinite() && s.q_nb.norm() > 0.0 &&
                s.vel_ned.allFinite() && s.rates_frd.allFinite() && std::isfinite(s.rotor_throttle);
  for (double a : s.surfaces_rad) finite = finite && std::isfinite(a);
  if (!finite)
    throw std::invalid_argument(
        "initial state: every value must be finite (and the attitude non-zero)");
  set_held(false);
  Eigen::Vector3d pos = s.pos_ned;
  pos.z() = std::min(pos.z(), -rest_height_m());
  ode_frame::set_position_ned(body_, pos);
  dQuaternion q;
  ode_frame::attitude_to_ode(s.q_nb.normalized(), q);
  dBodySetQuaternion(body_, q);
  ode_frame::set_velocity_ned(body_, s.vel_ned);
  ode_frame::set_rates_frd(body_, s.q_nb.normalized(), s.rates_frd);
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) servos_[i].reset(s.surfaces_rad[i]);
  propeller_ = Propeller(airframe_.propeller);
  if (s.rotor_throttle > 0.0) {
    // Spin up to the requested rotor speed without time passing (a running motor at start).
    Propeller p(airframe_.propeller);
    for (int i = 0; i < 2000; ++i) p.step(s.rotor_throttle, 0.0, 0.001);
    propeller_ = p;
  }
  external_force_frd_.setZero();
  airborne_ = -pos.z() > kAirborneHeightM;
  ground_event_ = GroundEvent::None;
  faulted_ = false;
  density_alt_m_ = -1e9;
  update_truth(Eigen::Vector3d::Zero(), 0.0, 0);
}

void AircraftModel::set_held(bool held) {
  if (held == (hold_ != nullptr)) return;
  if (held) {
    hold_ = dJointCreateFixed(world_, nullptr);
    dJointAttach(hold_, body_, nullptr);  // to the static world
    dJointSetFixed(hold_);                // at the body's present position and attitude
  } else {
    dJointDestroy(hold_);
    hold_ = nullptr;
  }
}

void AircraftModel::near_callback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<AircraftModel*>(data);
  dContact contact[kMaxContacts];
  const int n = dCollide(a, b, kMaxContacts, &contact[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    contact[i].surface.mode = dContactSoftERP | dContactSoftCFM | dContactApprox1;
    contact[i].surface.mu = self->airframe_.contact.friction;
    contact[i].surface.soft_erp = 0.2;
    contact[i].surface.soft_cfm = 1e-5;
    const dJointID j = dJointCreateContact(self->world_, self->contacts_, &contact[i]);
    dJointAttach(j, dGeomGetBody(contact[i].geom.g1), dGeomGetBody(contact[i].geom.g2));
  }
  self->contact_count_ += n;
}

void AircraftModel::attach_box(bool attach) {
  if (attach) {
    dGeomSetBody(box_, body_);
    ode_frame::set_geom_offset_frd(box_, airframe_.contact.box_offset_frd);
  } else {
    dGeomSetBody(box_, nullptr);  // ODE drops the offset; attach_box(true) sets it again
  }
  box_attached_ = attach;
}

void AircraftModel::collide() {
  contact_count_ = 0;
  // One box over one plane: only worth asking ODE when the box can reach the ground. Away from
  // it the box is detached from the body: ODE's step would otherwise move it every step (a
  // lock, dGeomMoved and an unlock per attached geom) for nothing. It only collides, so the
  // dynamics are the same either way; 1 m of hysteresis keeps it from toggling.
  const double height = -truth_.pos_ned.z();
  if (box_attached_ != (height < contact_radius_m_ + (box_attached_ ? 1.0 : 0.0))) {
    attach_box(!box_attached_);
  }
  if (height < contact_radius_m_) dSpaceCollide(space_, this, &near_callback);
}

bool AircraftModel::step(const fc::ActuatorCommands& cmd, const Eigen::Vector3d& wind_ned,
                         double dt_s, std::uint64_t time_us) {
  if (faulted_) return false;
  // One body-frame state per step (the truth of the last step, read from ODE once): every point
  // velocity, force and moment is formed here, and ODE gets one force and one torque.
  const Eigen::Vector3d v_air_cg = to_body(truth_.vel_ned - wind_ned);  // m/s, FRD
  const Eigen::Vector3d& w = truth_.rates_frd;

  std::array<double, fc::kActuatorCount> angle{};
  for (fc::Actuator a :
       {fc::Actuator::AilL, fc::Actuator::AilR, fc::Actuator::Ele, fc::Actuator::Rud}) {
    angle[fc::index_of(a)] = servos_[fc::index_of(a)].step(static_cast<double>(cmd[a]), dt_s);
  }

  // Forces at each centre of pressure, summed with their moments about the CG; pure couples
  // (surface moments, propeller reaction) added once. A non-finite load anywhere makes the sums
  // non-finite, and they are checked before ODE gets any: a NaN (a NaN command, a broken polar)
  // would enter ODE's state for good, and some ODE paths assert on it.
  Eigen::Vector3d force = external_force_frd_;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  const double rho = truth_.density;
  for (std::size_t i = 0; i < airframe_.surfaces.size(); ++i) {
    const SurfaceTerms& t = surfaces_[i];
    const PlaneLoad load = surface_plane_load(
        airframe_.surfaces[i], v_air_cg.dot(t.forward) + w.dot(t.cp_x_forward),
        v_air_cg.dot(t.up) + w.dot(t.cp_x_up), rho, t.flap_sign * angle[t.servo]);
    force += load.force_forward * t.forward + load.force_up * t.up;
    moment +=
        load.force_forward * t.cp_x_forward + load.force_up * t.cp_x_up + load.couple_span * t.span;
  }

  const PropellerDef& pd = airframe_.propeller;
  const double thrust = propeller_.step(static_cast<double>(cmd[fc::Actuator::Thr]),
                                        v_air_cg.dot(pd.axis_frd) + w.dot(prop_arm_), dt_s);
  force += thrust * pd.axis_frd;
  moment += thrust * prop_arm_ + propeller_.reaction_torque_nm() * pd.axis_frd;
  if (!(std::isfinite(dt_s) && dt_s > 0.0 && force.allFinite() && moment.allFinite())) {
    ++nonfinite_loads_;
    faulted_ = true;
    return false;
  }
  ode_frame::add_force_frd(body_, force);
  ode_frame::add_torque_frd(body_, moment);

  collide();
  dWorldStep(world_, dt_s);
  if (contact_count_ > 0) dJointGroupEmpty(contacts_);

  // Check ODE's own state before converting it, so the truth never holds a NaN (x - x is 0 for
  // every finite x and NaN for an infinity or a NaN, and a NaN stays in the sum).
  const auto residue = [](const dReal* v, int n) {
    double r = 0.0;
    for (int i = 0; i < n; ++i) r += v[i] - v[i];
    return r;
  };
  if (!(residue(ode_.pos, 3) + residue(ode_.quat, 4) + residue(ode_.vel, 3) +
            residue(ode_.rates, 3) ==
        0.0)) {
    ++nonfinite_states_;
    faulted_ = true;
    return false;
  }
  update_truth(wind_ned, dt_s, time_us);

  if (!airborne_ && -truth_.pos_ned.z() > kAirborneHeightM) airborne_ = true;
  if (airborne_ && truth_.in_contact && ground_event_ == GroundEvent::None) {
    const ContactDef& cd = airframe_.contact;
    GroundContact& g = ground_contact_;
    g.speed_m_s = truth_.vel_ned.norm();
    g.ground_speed_m_s = truth_.vel_ned.head<2>().norm();
    g.sink_m_s = truth_.vel_ned.z();
    g.bank_rad = std::abs(std::atan2(r_nb_(2, 1), r_nb_(2, 2)));
    g.tilt_rad = std::acos(std::clamp(r_nb_(2, 2), -1.0, 1.0));
    // A slow touch is gentle; a fast one only when it is a landing (a 10 m/s stall speed puts
    // every landing above crash_speed_m_s): sinking slowly, not faster over the ground than a
    // landing, wings near level.
    const bool landing = g.sink_m_s <= cd.crash_sink_rate_m_s &&
                         g.ground_speed_m_s <= cd.crash_ground_speed_m_s &&
                         g.bank_rad <= cd.crash_bank_rad;
    const bool fast = g.speed_m_s > cd.crash_speed_m_s && !landing;
    const bool hard = fast || g.tilt_rad > cd.crash_tilt_rad;
    ground_event_ = hard ? GroundEvent::Crash : GroundEvent::Touchdown;
  }
  return true;
}

void AircraftModel::update_truth(const Eigen::Vector3d& wind_ned, double dt_s,
                                 std::uint64_t time_us) {
  TruthState& t = truth_;
  prev_vel_ned_ = t.vel_ned;
  t.time_us = time_us;
  // Copied now and normalised when read: ODE's state may be non-finite by then (a fault keeps
  // the last finite truth).
  q_ode_ = {ode_.quat[0], ode_.quat[1], ode_.quat[2], ode_.quat[3]};
  r_nb_ = ode_frame::rotation_from_ode(ode_.rot);
  t.pos_ned = ode_frame::from_ode(ode_.pos);
  t.vel_ned = ode_frame::from_ode(ode_.vel);
  t.rates_frd = to_body(ode_frame::from_ode(ode_.rates));
  t.wind_ned = wind_ned;
  t.in_contact = contact_count_ > 0;
  const double alt = -t.pos_ned.z();
  if (std::abs(alt - density_alt_m_) > 0.5) {  // the ISA law is smooth; skip the pow() per step
    t.density = Atmosphere::density(home_alt_msl_m_ + alt);
    density_alt_m_ = alt;
  }
  truth_dt_s_ = dt_s;
  truth_stale_ = true;
}

void AircraftModel::complete_truth() const {
  TruthState& t = truth_;
  t.q_nb = ode_frame::attitude_from_ode(q_ode_.data());
  const Eigen::Vector3d g_ned(0.0, 0.0, Atmosphere::kGravity);
  const Eigen::Vector3d accel_ned = truth_dt_s_ > 0.0
                                        ? Eigen::Vector3d((t.vel_ned - prev_vel_ned_) / truth_dt_s_)
                                        : Eigen::Vector3d::Zero();
  t.accel_frd = to_body(accel_ned - g_ned);
  const Eigen::Vector3d v_air = to_body(t.vel_ned - t.wind_ned);
  t.airspeed_tas = v_air.norm();
  t.airspeed_ias = t.airspeed_tas * std::sqrt(t.density / Atmosphere::kSeaLevelDensity);
  // Reported angles only (the loads use each surface's own flow): the flight code's float
  // arctangent, within kReportedAngleErrorRad of the exact angles. Sideslip as
  // atan2(v, hypot(u, w)) = asin(v / V), which stays well conditioned near +-90 degrees.
  t.alpha_rad = static_cast<double>(
      fc::fast_atan2(static_cast<float>(v_air.z()), static_cast<float>(v_air.x())));
  t.beta_rad = static_cast<double>(
      fc::fast_atan2(static_cast<float>(v_air.y()),
                     static_cast<float>(std::sqrt(v_air.x() * v_air.x() + v_air.z() * v_air.z()))));
  t.thrust_n = propeller_.thrust_n();
  truth_stale_ = false;
}

std::array<double, fc::kActuatorCount> AircraftModel::actuator_state() const {
  std::array<double, fc::kActuatorCount> a{};
  for (std::size_t i = 0; i < fc::kActuatorCount; ++i) a[i] = servos_[i].angle_rad();
  a[fc::index_of(fc::Actuator::Thr)] = propeller_.rate_rad_s() / airframe_.propeller.max_rate_rad_s;
  return a;
}

double AircraftModel::total_energy_j() const {
  const double m = airframe_.mass_kg;
  Eigen::Matrix3d inertia;
  inertia << airframe_.ixx, airframe_.ixy, airframe_.ixz, airframe_.ixy, airframe_.iyy,
      airframe_.iyz, airframe_.ixz, airframe_.iyz, airframe_.izz;
  const Eigen::Vector3d& w = truth_.rates_frd;
  return m * Atmosphere::kGravity * -truth_.pos_ned.z() + 0.5 * m * truth_.vel_ned.squaredNorm() +
         0.5 * w.dot(inertia * w);
}

}  // namespace sim
