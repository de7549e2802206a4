// VehicleParams as the model-error hook: every field reaches the plant when it is built,
// and the per-propeller thrust factors act as documented.
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "host_sim/plant/hydrodynamics.hpp"
#include "plant_fixture.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;
using namespace auv::sim::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A state that excites every term: all velocities, attitudes, fins and two unequal rpms.
PlantState busy_state() {
  PlantState s;
  s.nu << 1.6, 0.15, -0.08, 0.03, -0.02, 0.05;
  s.eta << 10.0, -5.0, 30.0, 4.0 * kDeg, -3.0 * kDeg, 40.0 * kDeg;
  s.act = {5.0 * kDeg, -4.0 * kDeg, 1500.0, 1300.0};
  return s;
}

Eigen::Matrix<double, 12, 1> rates_of(const VehicleParams& p) {
  PlantConfig config;
  config.vehicle = p;
  const Plant plant(config);
  const PlantRates r = plant.rates(busy_state(), ActuatorCommand{}, Vec3(0.2, -0.1, 0.01));
  Eigen::Matrix<double, 12, 1> out;
  out << r.nu_dot, r.eta_dot;
  return out;
}

}  // namespace

TEST_GROUP(VehicleParams){};

TEST(VehicleParams, EveryDerivativeReachesThePlant) {
  const VehicleParams nominal = nps_auv2();
  const auto base = rates_of(nominal);
  constexpr std::size_t n = sizeof(HydroDerivatives) / sizeof(double);
  static_assert(sizeof(HydroDerivatives) == n * sizeof(double));
  for (std::size_t i = 0; i < n; ++i) {
    VehicleParams p = nominal;
    double values[n];
    std::memcpy(values, &p.d, sizeof values);
    values[i] *= 1.1;
    std::memcpy(&p.d, values, sizeof values);
    const auto changed = rates_of(p);
    if ((changed - base).cwiseAbs().maxCoeff() == 0.0) {
      FAIL(("HydroDerivatives field " + std::to_string(i) + " has no effect").c_str());
    }
  }
}

TEST(VehicleParams, EveryVehicleFieldReachesThePlant) {
  const VehicleParams nominal = nps_auv2();
  const auto base = rates_of(nominal);
  struct Field {
    const char* name;
    double* (*at)(VehicleParams&);
  };
  const Field fields[] = {
      {"length_m", [](VehicleParams& p) { return &p.length_m; }},
      {"gravity_mps2", [](VehicleParams& p) { return &p.gravity_mps2; }},
      {"weight_n", [](VehicleParams& p) { return &p.weight_n; }},
      {"buoyancy_n", [](VehicleParams& p) { return &p.buoyancy_n; }},
      {"water_density_kgpm3", [](VehicleParams& p) { return &p.water_density_kgpm3; }},
      {"cg_m[0]", [](VehicleParams& p) { return &p.cg_m[0]; }},
      {"cg_m[1]", [](VehicleParams& p) { return &p.cg_m[1]; }},
      {"cg_m[2]", [](VehicleParams& p) { return &p.cg_m[2]; }},
      {"cb_m[0]", [](VehicleParams& p) { return &p.cb_m[0]; }},
      {"cb_m[1]", [](VehicleParams& p) { return &p.cb_m[1]; }},
      {"cb_m[2]", [](VehicleParams& p) { return &p.cb_m[2]; }},
      {"ix_kgm2", [](VehicleParams& p) { return &p.ix_kgm2; }},
      {"iy_kgm2", [](VehicleParams& p) { return &p.iy_kgm2; }},
      {"iz_kgm2", [](VehicleParams& p) { return &p.iz_kgm2; }},
      {"ixy_kgm2", [](VehicleParams& p) { return &p.ixy_kgm2; }},
      {"iyz_kgm2", [](VehicleParams& p) { return &p.iyz_kgm2; }},
      {"ixz_kgm2", [](VehicleParams& p) { return &p.ixz_kgm2; }},
      {"cd_sway", [](VehicleParams& p) { return &p.cd_sway; }},
      {"cd_heave", [](VehicleParams& p) { return &p.cd_heave; }},
      {"strip_height_m", [](VehicleParams& p) { return &p.strip_height_m; }},
      {"strip_breadth_m", [](VehicleParams& p) { return &p.strip_breadth_m; }},
      {"cd0", [](VehicleParams& p) { return &p.cd0; }},
      {"prop_advance_m", [](VehicleParams& p) { return &p.prop_advance_m; }},
      {"prop_lateral_offset_m", [](VehicleParams& p) { return &p.prop_lateral_offset_m; }},
      {"thrust_factor_port", [](VehicleParams& p) { return &p.thrust_factor_port; }},
      {"thrust_factor_stbd", [](VehicleParams& p) { return &p.thrust_factor_stbd; }},
  };
  for (const Field& f : fields) {
    VehicleParams p = nominal;
    double* value = f.at(p);
    *value = *value == 0.0 ? 0.01 : 1.1 * *value;
    if ((rates_of(p) - base).cwiseAbs().maxCoeff() == 0.0) {
      FAIL((std::string(f.name) + " has no effect").c_str());
    }
  }
  VehicleParams strips = nominal;
  strips.cross_flow_strips = 7;
  CHECK((rates_of(strips) - base).cwiseAbs().maxCoeff() > 0.0);
}

TEST(VehicleParams, NominalThrustFactorsAreOne) {
  const VehicleParams p = nps_auv2();
  DOUBLES_EQUAL(1.0, p.thrust_factor_port, 0.0);
  DOUBLES_EQUAL(1.0, p.thrust_factor_stbd, 0.0);
}

TEST(VehicleParams, WeakPortPropellerYawsToPort) {
  // The port propeller (y = -offset) pushes the bow to starboard; a weaker one pushes less,
  // so at equal rpm the bow goes to port (negative yaw rate).
  PlantConfig config;
  config.vehicle.thrust_factor_port = 0.7;
  Plant plant(config);
  PlantState s;
  s.eta(2) = 50.0;
  plant.reset(s);
  run_for(plant, both_props(1432.4), 60.0);
  CHECK(plant.state().nu(5) < -1e-3);
  CHECK(plant.state().eta(5) < -5.0 * kDeg);

  config.vehicle.thrust_factor_port = 1.0;
  config.vehicle.thrust_factor_stbd = 0.7;
  Plant mirror(config);
  mirror.reset(s);
  run_for(mirror, both_props(1432.4), 60.0);
  CHECK(mirror.state().nu(5) > 1e-3);  // and a weak starboard one to starboard
}

TEST(VehicleParams, ZeroThrustFactorIsAStoppedPropellersThrustAndWash) {
  // Forces at speed with one factor 0 equal those with that propeller at 0 rpm: no thrust,
  // and no share in the slipstream over the fins.
  VehicleParams dead_port = nps_auv2();
  dead_port.thrust_factor_port = 0.0;
  Vec6 nu_r;
  nu_r << 1.5, 0.1, 0.05, 0.01, 0.02, -0.03;
  const ActuatorState running{3.0 * kDeg, 5.0 * kDeg, 1500.0, 1500.0};
  const ActuatorState stopped{3.0 * kDeg, 5.0 * kDeg, 0.0, 1500.0};
  const Vec6 a = control_forces(dead_port, nu_r, running);
  const Vec6 b = control_forces(nps_auv2(), nu_r, stopped);
  CHECK((a - b).cwiseAbs().maxCoeff() <= 1e-12 * b.cwiseAbs().maxCoeff());

  // Both factors 0: commanded rpm moves nothing.
  PlantConfig config;
  config.vehicle.thrust_factor_port = config.vehicle.thrust_factor_stbd = 0.0;
  Plant plant(config);
  PlantState s;
  s.eta(2) = 50.0;
  plant.reset(s);
  run_for(plant, both_props(2000.0), 30.0);
  CHECK(plant.state().nu.norm() < 1e-12);
  CHECK(plant.state().eta.head<2>().norm() < 1e-12);
}

TEST(VehicleParams, WeakPropellerGivesTheFinsLessWash) {
  VehicleParams weak = nps_auv2();
  weak.thrust_factor_port = weak.thrust_factor_stbd = 0.5;
  Vec6 nu_r = Vec6::Zero();
  nu_r(0) = 1.8;
  const auto stern_moment = [&](const VehicleParams& p) {
    const ActuatorState with{0.0, 10.0 * kDeg, 2000.0, 2000.0};
    const ActuatorState without{0.0, 0.0, 2000.0, 2000.0};
    return control_forces(p, nu_r, with)(4) - control_forces(p, nu_r, without)(4);
  };
  const double full = std::fabs(stern_moment(nps_auv2()));
  const double half = std::fabs(stern_moment(weak));
  CHECK(half < full);
  // Half the thrust at the same rpm is the wash of the rpm that gives that thrust.
  const double wash_weak = propeller_wash_factor(nps_auv2(), 2000.0 / std::sqrt(2.0), 1.8);
  const double wash_of_weak =
      propeller_wash_factor(scale_coefficients(weak), 0.5 * 2000.0 * 2000.0, 1.8);
  DOUBLES_EQUAL(wash_weak, wash_of_weak, 1e-12);
}
