// Actuator offsets and faults: hand-computed commands, and a stuck rudder in the plant.
#include <cmath>

#include "host_sim/plant/plant.hpp"
#include "host_sim/uncertainty/actuator_faults.hpp"

#include <CppUTest/TestHarness.h>

using namespace auv::sim;

TEST_GROUP(ActuatorFaults){};

TEST(ActuatorFaults, OffsetsAddToTheCommand) {
  ActuatorErrors e;
  e.rudder_offset_rad = 0.02;
  e.stern_offset_rad = -0.01;
  ActuatorFaultModel m(e);
  const ActuatorCommand out = m.applied(0.0, {0.1, 0.2, 1000, 1100}, ActuatorState{});
  DOUBLES_EQUAL(0.12, out.rudder_rad, 1e-15);
  DOUBLES_EQUAL(0.19, out.stern_rad, 1e-15);
  DOUBLES_EQUAL(1000, out.rpm_port, 0);
  DOUBLES_EQUAL(1100, out.rpm_stbd, 0);
}

TEST(ActuatorFaults, StoppedPropellerFromItsTime) {
  ActuatorErrors e;
  e.stopped_propeller = PropellerId::kStarboard;
  e.stopped_at_s = 30.0;
  ActuatorFaultModel m(e);
  DOUBLES_EQUAL(1200, m.applied(29.9, {0, 0, 1200, 1200}, {}).rpm_stbd, 0);
  DOUBLES_EQUAL(0, m.applied(30.0, {0, 0, 1200, 1200}, {}).rpm_stbd, 0);
  DOUBLES_EQUAL(1200, m.applied(30.0, {0, 0, 1200, 1200}, {}).rpm_port, 0);
}

TEST(ActuatorFaults, StuckRudderStaysWhereItWasWhateverTheCommand) {
  ActuatorErrors e;
  e.stuck_fin = FinId::kRudder;
  e.stuck_at_s = 10.0;
  ActuatorFaultModel faults(e);
  Plant plant{PlantConfig{}};
  PlantState s;
  s.eta(2) = 20.0;
  s.nu(0) = 1.5;
  plant.reset(s);
  OceanCurrent still{CurrentConfig{}};
  double stuck_at = 0.0;
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double t = 0.1 * k;
    // The autopilot swings the rudder +-0.2 rad with a 4 s period.
    const double wanted = 0.2 * std::sin(2.0 * M_PI * t / 4.0);
    const ActuatorCommand cmd = faults.applied(t, {wanted, 0.0, 1200, 1200}, plant.state().act);
    if (k == 100) {
      CHECK(faults.fin_stuck());
      stuck_at = plant.state().act.rudder_rad;
      CHECK(std::fabs(stuck_at) > 0.01);  // stuck somewhere off centre, not at zero
    }
    if (k > 100)
      worst = std::fmax(worst, std::fabs(plant.state().act.rudder_rad - stuck_at));
    plant.advance(cmd, still, 10);
  }
  // The servo holds it: the lag settles the last 0.1 s of motion; beyond that it is fixed.
  CHECK(worst < 0.01);
}
