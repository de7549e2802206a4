// Model error on the plant: the groups scale the right coefficients, a CG moved forward
// gives the hand-computed pitch at rest, net buoyancy the hand-computed heave force.
#include <cmath>

#include "host_sim/plant/plant.hpp"
#include "host_sim/uncertainty/model_error.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;

TEST_GROUP(ModelError){};

TEST(ModelError, FactorsScaleTheirGroupsOnly) {
  const VehicleParams n = nps_auv2();
  ModelError e;
  e.linear_damping = 1.2;
  e.rudder = 0.8;
  e.added_mass = 1.1;
  e.inertia = 0.9;
  ActuatorErrors a;
  a.rudder_effectiveness = 0.5;
  a.port_thrust = 0.7;
  e.thrust = 1.1;
  const VehicleParams p = perturbed_vehicle(n, e, a);
  DOUBLES_EQUAL(1.2 * n.d.Yv, p.d.Yv, 1e-15);
  DOUBLES_EQUAL(1.2 * n.d.Kp, p.d.Kp, 1e-15);
  DOUBLES_EQUAL(0.8 * 0.5 * n.d.Ndr, p.d.Ndr, 1e-15);
  DOUBLES_EQUAL(n.d.Mds, p.d.Mds, 0.0);  // stern plane untouched
  DOUBLES_EQUAL(1.1 * n.d.Zwdot, p.d.Zwdot, 1e-15);
  DOUBLES_EQUAL(0.9 * n.iy_kgm2, p.iy_kgm2, 1e-9);
  DOUBLES_EQUAL(1.1 * 0.7, p.thrust_factor_port, 1e-15);
  DOUBLES_EQUAL(1.1, p.thrust_factor_stbd, 1e-15);
  DOUBLES_EQUAL(n.d.Xvv, p.d.Xvv, 0.0);  // quadratic terms are not in any group
}

TEST(ModelError, CgForwardPitchesTheVehicleAtRestToAtanOfOffsetOverBg) {
  // At rest the only pitch moment is the restoring one: W (z_g sin theta + x_g cos theta)
  // (CB at the origin, B = W), zero at tan theta = -x_g / z_g: nose down for a CG forward.
  ModelError e;
  e.cg_offset_x_m = 0.01;
  PlantConfig c;
  c.vehicle = perturbed_vehicle(nps_auv2(), e, ActuatorErrors{});
  const Plant plant(c);
  const double zg = nps_auv2().cg_m[2];
  const double theta = std::atan(-0.01 / zg);  // -9.3 deg
  PlantState at_rest;
  at_rest.eta(2) = 20.0;
  at_rest.eta(4) = theta;
  const PlantRates r = plant.rates(at_rest, ActuatorCommand{}, Vec3::Zero());
  DOUBLES_EQUAL(0.0, r.nu_dot(4), 1e-12);
  at_rest.eta(4) = 0.0;  // level, it pitches nose down
  CHECK(plant.rates(at_rest, ActuatorCommand{}, Vec3::Zero()).nu_dot(4) < -1e-3);
}

TEST(ModelError, NetBuoyancyIsAnUpwardForceOfItsSize) {
  // Level at rest: the generalised force is [0, 0, -dB, 0, 0, 0] (CB at the origin), so the
  // acceleration is M^-1 of it.
  ModelError e;
  e.net_buoyancy_n = 534.0;
  PlantConfig c;
  c.vehicle = perturbed_vehicle(nps_auv2(), e, ActuatorErrors{});
  const Plant plant(c);
  PlantState s;
  s.eta(2) = 20.0;
  const PlantRates r = plant.rates(s, ActuatorCommand{}, Vec3::Zero());
  Vec6 tau = Vec6::Zero();
  tau(2) = -534.0;
  const Vec6 expected = plant.mass_matrix().inverse() * tau;
  for (int i = 0; i < 6; ++i)
    DOUBLES_EQUAL(expected(i), r.nu_dot(i), 1e-12);
  CHECK(r.nu_dot(2) < 0.0);  // up
}
