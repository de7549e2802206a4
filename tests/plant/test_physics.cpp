// Physics of the plant: rest, steady speed, turning, diving, drift with the current,
// energy decay, low-speed start, surfacing, integrator order.
#include <cmath>
#include <numbers>

#include "host_sim/plant/hydrodynamics.hpp"
#include "host_sim/plant/kinematics.hpp"
#include "plant_fixture.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;
using namespace auv::sim::test;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Healey's propulsion balance: steady straight-line u = 0.012 n [rad/s].
double healey_steady_speed(double rpm) {
  return 0.012 * rpm * 2.0 * std::numbers::pi / 60.0;
}
}  // namespace

TEST_GROUP(Physics){};

TEST(Physics, NeutralVehicleAtRestStaysAtRest) {
  Plant plant = plant_at_rest(20.0);
  run_for(plant, ActuatorCommand{}, 60.0);
  CHECK(plant.state().nu.norm() < 1e-12);
  DOUBLES_EQUAL(20.0, plant.state().eta(2), 1e-12);
  CHECK(plant.state().eta.head<2>().norm() < 1e-12);
}

TEST(Physics, SteadySurgeSpeedRisesMonotonicallyWithRpm) {
  double previous = 0.0;
  for (const double rpm : {250.0, 500.0, 1000.0, 1500.0, 2000.0, 2450.0}) {
    // Quadratic drag: u(t) = U tanh(t / tau), tau = m_u / (k U) with m_u ~ 6023 kg and
    // k = 1/2 rho L^2 Cd0 ~ 55.4 N s^2/m^2; ten time constants leave < 1e-8 of U.
    const double tau_s = 6023.0 / (55.4 * healey_steady_speed(rpm));
    Plant plant = plant_at_rest();
    run_for(plant, both_props(rpm), 10.0 * tau_s);
    const double u = plant.state().nu(0);
    CHECK(u > previous);
    // Straight ahead with fins at zero, thrust balances Healey's hull drag exactly.
    DOUBLES_EQUAL(healey_steady_speed(rpm), u, 0.002 * healey_steady_speed(rpm));
    previous = u;
  }
}

TEST(Physics, PositiveRudderTurnsToPortAndSettlesOnACircle) {
  Plant plant = plant_at_rest();
  ActuatorCommand cmd = both_props(1432.4);
  run_for(plant, cmd, 60.0);
  cmd.rudder_rad = 15.0 * kDeg;
  run_for(plant, cmd, 200.0);
  const double r1 = plant.state().nu(5);
  CHECK(r1 < -0.01);  // port turn: yaw rate negative
  // Steady: the yaw rate and the horizontal speed no longer change, so the ground track
  // is a circle of radius U / |r|; check the radius from the positions half a turn apart.
  const Vec3 v1 = Plant::velocity_ned(plant.state());
  const double radius = v1.head<2>().norm() / std::fabs(r1);
  const double half_turn_s = std::numbers::pi / std::fabs(r1);
  const Vec6 eta1 = plant.state().eta;
  run_for(plant, cmd, half_turn_s);
  const Vec6 eta2 = plant.state().eta;
  DOUBLES_EQUAL(r1, plant.state().nu(5), 0.01 * std::fabs(r1));
  const double chord = (eta2.head<2>() - eta1.head<2>()).norm();
  DOUBLES_EQUAL(2.0 * radius, chord, 0.02 * chord);
}

TEST(Physics, PositiveSternPlanePitchesNoseDownAndDives) {
  Plant plant = plant_at_rest(30.0);
  ActuatorCommand cmd = both_props(1432.4);
  run_for(plant, cmd, 120.0);
  const double z0 = plant.state().eta(2);
  cmd.stern_rad = 5.0 * kDeg;
  run_for(plant, cmd, 10.0);
  CHECK(plant.state().eta(4) < -1.0 * kDeg);  // nose down
  CHECK(plant.state().eta(2) > z0 + 1.0);     // deeper by more than a metre
}

TEST(Physics, NegativeSternPlanePitchesNoseUpAndRises) {
  Plant plant = plant_at_rest(30.0);
  ActuatorCommand cmd = both_props(1432.4);
  run_for(plant, cmd, 120.0);
  const double z0 = plant.state().eta(2);
  cmd.stern_rad = -5.0 * kDeg;
  run_for(plant, cmd, 10.0);
  CHECK(plant.state().eta(4) > 1.0 * kDeg);
  CHECK(plant.state().eta(2) < z0 - 1.0);
}

TEST(Physics, WithoutThrustTheVehicleDriftsWithTheCurrent) {
  // From rest over ground in a 0.5 m/s current towards the east, drag takes the vehicle up
  // to the water's velocity. The decay is slow by nature: sway by quadratic cross-flow drag
  // (no lift at u_r = 0), surge by the small hull drag 1/2 rho L^2 Cd0 u|u| (u_r ~ 1/t);
  // so require a relative speed that only falls and ends below 15 % of the current.
  const Vec3 current(0.0, 0.5, 0.0);
  Plant plant = plant_at_rest();
  run_for(plant, ActuatorCommand{}, 100.0, current);
  double previous = (Plant::velocity_ned(plant.state()) - current).norm();
  for (int k = 0; k < 28; ++k) {
    run_for(plant, ActuatorCommand{}, 50.0, current);
    const double relative = (Plant::velocity_ned(plant.state()) - current).norm();
    CHECK(relative < previous);
    previous = relative;
  }
  CHECK(previous < 0.15 * current.norm());
  CHECK(plant.state().eta(1) > 0.8 * 0.5 * 1500.0);  // carried east with the water
}

TEST(Physics, MovingWithTheWaterStaysWithTheWater) {
  // nu_r = 0: no hydrodynamic force, so the vehicle keeps the current's velocity exactly.
  const Vec3 current(0.3, -0.2, 0.0);
  Plant plant = plant_at_rest();
  PlantState s = plant.state();
  s.eta(5) = 0.7;
  s.nu.head<3>() = rotation_body_to_ned(0, 0, 0.7).transpose() * current;
  plant.reset(s);
  run_for(plant, ActuatorCommand{}, 100.0, current);
  CHECK((Plant::velocity_ned(plant.state()) - current).norm() < 1e-9);
}

TEST(Physics, WithoutThrustKineticEnergyRelativeToWaterDecays) {
  const Vec3 current(0.2, 0.1, 0.0);
  Plant plant = plant_at_rest();
  PlantState s = plant.state();
  s.nu << 2.0, 0.3, 0.2, 0.05, 0.04, 0.1;
  plant.reset(s);
  const double e0 = plant.kinetic_energy_relative_j(plant.state(), current);
  // Total mechanical energy relative to the water (kinetic + the pendulum potential of the
  // low centre of gravity) must not rise; sample every second.
  const double zgw = 0.061 * 53400.0;
  const auto energy = [&]() {
    const PlantState& x = plant.state();
    return plant.kinetic_energy_relative_j(x, current) +
           zgw * (1.0 - std::cos(x.eta(3)) * std::cos(x.eta(4)));
  };
  double previous = energy();
  for (int k = 0; k < 300; ++k) {
    run_for(plant, ActuatorCommand{}, 1.0, current);
    const double e = energy();
    CHECK(e <= previous * (1.0 + 1e-9));
    previous = e;
  }
  CHECK(plant.kinetic_energy_relative_j(plant.state(), current) < 0.05 * e0);
}

TEST(Physics, StartFromRestWithFullCommandsStaysFinite) {
  // The paper's mission starts at u = 0: every 1/u term must be guarded.
  Plant plant = plant_at_rest(0.5);
  ActuatorCommand cmd = both_props(2450.0);
  cmd.rudder_rad = 20.0 * kDeg;
  cmd.stern_rad = 20.0 * kDeg;
  for (int i = 0; i < 200; ++i) {
    plant.step(cmd, Vec3(0.0, 0.25, 0.0));
    CHECK(plant.finite());
  }
  CHECK(plant.state().nu(0) > 0.0);
}

TEST(Physics, ReversePropellersBrakeTheVehicle) {
  // Crash stop from 1.5 m/s: reverse thrust takes the speed down; the run stays finite.
  // (Sustained sternway is outside Healey's model, whose coefficients are for headway: a
  // torpedo hull going astern is directionally unstable, see docs/vehicle-model.md.)
  Plant plant = plant_at_rest();
  run_for(plant, both_props(1500.0), 60.0);
  const double u0 = plant.state().nu(0);
  run_for(plant, both_props(-1500.0), 25.0);  // ~35 s to stop: 6023 kg x 1.5 m/s / ~260 N
  CHECK(plant.finite());
  CHECK(plant.state().nu(0) < 0.5 * u0);
}

TEST(Physics, RisingAboveTheSurfaceIsFlagged) {
  Plant plant = plant_at_rest(2.0);
  ActuatorCommand cmd = both_props(2000.0);
  CHECK_FALSE(plant.surfaced());
  run_for(plant, cmd, 20.0);
  cmd.stern_rad = -20.0 * kDeg;
  run_for(plant, cmd, 30.0);
  CHECK(plant.surfaced());
  CHECK(plant.first_surfaced_time_s() > 20.0);
}

TEST(Physics, DifferentialThrustYawsTowardsTheSlowerPropeller) {
  Plant plant = plant_at_rest();
  ActuatorCommand cmd;
  cmd.rpm_port = 1600.0;
  cmd.rpm_stbd = 1200.0;
  run_for(plant, cmd, 60.0);
  CHECK(plant.state().nu(5) > 0.0);  // port pushes harder: bow to starboard
}

TEST(Physics, Rk4ErrorShrinksWithTheFourthPowerOfTheStep) {
  // Same manoeuvre at h, h/2 and a fine reference: error ratio ~ 2^4.
  const auto final_state = [](double h) {
    Plant plant = plant_at_rest(30.0, h);
    ActuatorCommand cmd = both_props(1432.4);
    cmd.rudder_rad = 10.0 * kDeg;
    cmd.stern_rad = 3.0 * kDeg;
    PlantState s = plant.state();
    s.nu(0) = 1.5;
    s.act = {cmd.rudder_rad, cmd.stern_rad, 1432.4, 1432.4};  // no actuator kinks
    plant.reset(s);
    run_for(plant, cmd, 20.0);
    return plant.state().eta;
  };
  const Vec6 ref = final_state(0.0025);
  const double e1 = (final_state(0.04) - ref).head<3>().norm();
  const double e2 = (final_state(0.02) - ref).head<3>().norm();
  CHECK(e1 > 0.0 && e2 > 0.0);
  const double ratio = e1 / e2;
  CHECK(ratio > 10.0 && ratio < 22.0);
}

namespace {
// Pitch moment of 10 deg of stern plane alone (with minus without) at surge u_r.
double stern_moment(double u_r, double rpm) {
  const VehicleParams p = nps_auv2();
  Vec6 nu_r = Vec6::Zero();
  nu_r(0) = u_r;
  ActuatorState with{0.0, 10.0 * kDeg, rpm, rpm};
  ActuatorState without{0.0, 0.0, rpm, rpm};
  return control_forces(p, nu_r, with)(4) - control_forces(p, nu_r, without)(4);
}
}  // namespace

TEST(Physics, FinAuthorityFromAsternIsNoLargerThanFromAhead) {
  for (const double u : {0.25, 1.0, 1.8}) {
    for (const double rpm : {0.0, 1432.4, 2450.0, -1500.0}) {
      const double ahead = stern_moment(u, rpm);
      const double astern = stern_moment(-u, rpm);
      CHECK(std::fabs(astern) <= std::fabs(ahead) + 1e-9);
      CHECK(ahead < 0.0);    // positive stern plane, headway: nose down
      CHECK(astern >= 0.0);  // flow from astern reverses the lift
    }
  }
}

TEST(Physics, ReversingThePropellersGivesTheFinsNoExtraAuthority) {
  // A reversing propeller sends no wash aft over the fins: like a stopped one.
  DOUBLES_EQUAL(stern_moment(1.8, 0.0), stern_moment(1.8, -2450.0), 1e-9);
  CHECK(std::fabs(stern_moment(1.8, 1432.4)) > std::fabs(stern_moment(1.8, 0.0)));
}

TEST(Physics, WashFactorIsZeroAtTheDesignPoint) {
  // prop = 0.012 n / u = 1 gives Ct = Ct1, so epsilon = 0.
  const VehicleParams p = nps_auv2();
  DOUBLES_EQUAL(0.0, propeller_wash_factor(p, 1432.4, healey_steady_speed(1432.4)), 1e-12);
  DOUBLES_EQUAL(-1.0, propeller_wash_factor(p, 0.0, 1.0), 1e-12);
  DOUBLES_EQUAL(-1.0, propeller_wash_factor(p, -2450.0, 1.8), 1e-12);
  CHECK(std::isfinite(propeller_wash_factor(p, 2450.0, 0.0)));
}
