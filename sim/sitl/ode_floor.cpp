// SPDX-License-Identifier: MIT
#include "sim/sitl/ode_floor.hpp"

#include <ode/ode.h>

#include <ctime>

#include "sim/physics/airframe.hpp"

namespace sim::sitl {

OdeFloorResult run_ode_floor(std::uint64_t steps, std::uint32_t rate_hz) {
  dInitODE2(0);
  const Airframe a = default_airframe();
  const dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0.0, 0.0, -9.80665);
  const dBodyID body = dBodyCreate(world);
  dMass m;
  dMassSetParameters(&m, a.mass_kg, 0.0, 0.0, 0.0, a.ixx, a.iyy, a.izz, -a.ixy, -a.ixz, a.iyz);
  dBodySetMass(body, &m);
  dBodySetFiniteRotationMode(body, 1);
  dBodySetGyroscopicMode(body, 1);
  dBodySetAutoDisableFlag(body, 0);
  dBodySetPosition(body, 0.0, 0.0, 100.0);
  dBodySetLinearVel(body, 15.0, 0.0, 0.0);
  dBodySetAngularVel(body, 0.1, 0.05, 0.02);
  // Lift balancing the weight a little ahead of the CG, thrust on the nose, a small couple.
  const double lift = a.mass_kg * 9.80665;
  const double dt = 1.0 / rate_hz;
  const std::clock_t c0 = std::clock();
  for (std::uint64_t k = 0; k < steps; ++k) {
    dBodyAddRelForceAtRelPos(body, 0.0, 0.0, lift, 0.01, 0.0, 0.0);
    dBodyAddRelForceAtRelPos(body, 3.0, 0.0, 0.0, 0.3, 0.0, 0.0);
    dBodyAddRelTorque(body, 0.001, -0.002, 0.0005);
    dWorldStep(world, dt);
  }
  OdeFloorResult r;
  r.cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.simulated_s = static_cast<double>(steps) * dt;
  r.final_x_m = dBodyGetPosition(body)[0];
  dWorldDestroy(world);
  dCloseODE();  // pairs the dInitODE2 above (ODE counts them)
  return r;
}

}  // namespace sim::sitl
