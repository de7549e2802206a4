// Depth-varying current (shear and veer): the profile and its gradient, zero shear exactly
// as before, drift with the water at the vehicle's depth, and the material derivative
// R^T (dv_c/dz) z_dot on a body that sinks through the shear.
#include <cmath>
#include <numbers>

#include "host_sim/plant/kinematics.hpp"
#include "plant_fixture.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;
using namespace auv::sim::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

CurrentConfig sheared(double speed_mps, double direction_rad, double shear, double veer) {
  CurrentConfig c;
  c.speed_mps = speed_mps;
  c.direction_rad = direction_rad;
  c.shear_mps_per_m = shear;
  c.veer_rad_per_m = veer;
  return c;
}

bool same(const PlantState& a, const PlantState& b) {
  return a.nu == b.nu && a.eta == b.eta && a.act.rudder_rad == b.act.rudder_rad &&
         a.act.stern_rad == b.act.stern_rad && a.act.rpm_port == b.act.rpm_port &&
         a.act.rpm_stbd == b.act.rpm_stbd && a.time_s == b.time_s;
}

// A hull with inertia and added mass and no other force: no lift, damping, drag,
// propulsion or restoring moment, and no CG offset.
VehicleParams added_mass_only() {
  VehicleParams p = nps_auv2();
  const HydroDerivatives all = p.d;
  p.d = HydroDerivatives{};
  p.d.Xudot = all.Xudot, p.d.Yvdot = all.Yvdot, p.d.Ypdot = all.Ypdot, p.d.Yrdot = all.Yrdot;
  p.d.Zwdot = all.Zwdot, p.d.Zqdot = all.Zqdot, p.d.Kvdot = all.Kvdot, p.d.Kpdot = all.Kpdot;
  p.d.Krdot = all.Krdot, p.d.Mwdot = all.Mwdot, p.d.Mqdot = all.Mqdot, p.d.Nvdot = all.Nvdot;
  p.d.Npdot = all.Npdot, p.d.Nrdot = all.Nrdot;
  p.cd_sway = p.cd_heave = p.cd0 = 0.0;
  p.cg_m[2] = 0.0;
  p.ixy_kgm2 = p.iyz_kgm2 = p.ixz_kgm2 = 0.0;
  return p;
}

}  // namespace

TEST_GROUP(ShearCurrent){};

TEST(ShearCurrent, WithoutShearTheCurrentIsTheSameAtEveryDepth) {
  CurrentConfig c;
  c.speed_mps = 0.25;
  c.direction_rad = 1.2;
  c.vertical_mps = 0.01;
  const OceanCurrent current(c);
  CHECK_FALSE(current.sheared());
  for (const double z : {0.0, 7.5, 300.0}) {
    CHECK(current.velocity_ned_at(z) == current.velocity_ned());
    const CurrentSample s = current.at_depth(z);
    CHECK(s.velocity_ned == current.velocity_ned());
    CHECK(s.dvel_ddepth_ned == Vec3::Zero());
  }
}

TEST(ShearCurrent, SpeedAndDirectionChangeLinearlyWithDepth) {
  CurrentConfig c = sheared(0.3, 0.0, -0.01, 0.02);
  c.vertical_mps = 0.005;
  const OceanCurrent current(c);
  CHECK(current.sheared());
  CHECK(current.velocity_ned_at(0.0) == current.velocity_ned());
  const Vec3 v = current.velocity_ned_at(10.0);  // 0.2 m/s towards 0.2 rad
  DOUBLES_EQUAL(0.2 * std::cos(0.2), v.x(), 1e-15);
  DOUBLES_EQUAL(0.2 * std::sin(0.2), v.y(), 1e-15);
  DOUBLES_EQUAL(0.005, v.z(), 0.0);
}

TEST(ShearCurrent, SpeedStopsAtZeroInsteadOfReversing) {
  const OceanCurrent current(sheared(0.3, 0.5, -0.01, 0.02));
  for (const double z : {30.0, 45.0, 200.0}) {
    const CurrentSample s = current.at_depth(z);
    CHECK(s.velocity_ned.norm() == 0.0);
    CHECK(s.dvel_ddepth_ned.norm() == 0.0);
  }
  CHECK(current.velocity_ned_at(29.0).norm() > 0.0);
}

TEST(ShearCurrent, GradientIsTheDerivativeOfTheProfile) {
  const OceanCurrent current(sheared(0.4, -2.0, 0.006, -0.015));
  for (const double z : {0.0, 5.0, 40.0, 120.0}) {
    const double dz = 1e-4;
    const Vec3 numeric =
        (current.velocity_ned_at(z + dz) - current.velocity_ned_at(z - dz)) / (2.0 * dz);
    const Vec3 g = current.at_depth(z).dvel_ddepth_ned;
    CHECK((numeric - g).norm() < 1e-9);
    CHECK(g.norm() > 1e-3);
  }
}

TEST(ShearCurrent, ZeroShearAdvanceIsBitIdenticalToTheUniformStep) {
  // advance() with a current that has no shear is exactly the former loop: step with the
  // current's velocity, then advance the current; constant and Gauss-Markov.
  for (const bool varying : {false, true}) {
    CurrentConfig c;
    c.speed_mps = 0.25;
    c.direction_rad = std::numbers::pi / 2.0;
    c.vertical_mps = 0.002;
    c.varying = varying;
    c.seed = 5;
    OceanCurrent a(c), b(c);
    Plant pa = plant_at_rest(20.0), pb = plant_at_rest(20.0);
    ActuatorCommand cmd = both_props(1432.4);
    cmd.rudder_rad = 10.0 * kDeg;
    cmd.stern_rad = 4.0 * kDeg;
    for (int tick = 0; tick < 600; ++tick) {
      pa.advance(cmd, a, 10);
      for (int i = 0; i < 10; ++i) {
        pb.step(cmd, b.velocity_ned());
        b.advance(pb.config().step_s);
      }
    }
    CHECK(same(pa.state(), pb.state()));
    CHECK(std::fabs(pa.state().eta(2) - 20.0) > 1.0);  // it moved through the water column
  }
}

TEST(ShearCurrent, MovingWithTheWaterAtItsDepthStaysWithIt) {
  // nu_r = 0 at constant depth: no force, and z_dot = 0, so the shear term is 0 as well.
  const OceanCurrent current(sheared(0.1, 0.3, 0.008, 0.01));
  Plant plant = plant_at_rest(40.0);
  PlantState s = plant.state();
  s.eta(5) = 0.7;
  s.nu.head<3>() = rotation_body_to_ned(0, 0, 0.7).transpose() * current.velocity_ned_at(40.0);
  plant.reset(s);
  OceanCurrent running = current;
  plant.advance(ActuatorCommand{}, running, 10000);
  CHECK((Plant::velocity_ned(plant.state()) - current.velocity_ned_at(40.0)).norm() < 1e-9);
  DOUBLES_EQUAL(40.0, plant.state().eta(2), 1e-9);
}

TEST(ShearCurrent, WithoutThrustTheVehicleDriftsWithTheCurrentAtItsDepth) {
  // 0.1 m/s at the surface, 0.5 m/s at 50 m, towards the east: from rest at 50 m the
  // vehicle is taken up to the water's velocity there, not the surface's (as in the
  // uniform drift test, the decay by quadratic drag is slow: 15 % after 1500 s).
  OceanCurrent current(sheared(0.1, std::numbers::pi / 2.0, 0.008, 0.0));
  Plant plant = plant_at_rest(50.0);
  const auto relative = [&]() {
    const Vec3 local = current.velocity_ned_at(plant.state().eta(2));
    return (Plant::velocity_ned(plant.state()) - local).norm() / local.norm();
  };
  plant.advance(ActuatorCommand{}, current, 10000);
  double previous = relative();
  for (int k = 0; k < 28; ++k) {
    plant.advance(ActuatorCommand{}, current, 5000);
    const double now = relative();
    CHECK(now < previous);
    previous = now;
  }
  CHECK(previous < 0.15);
  CHECK(std::fabs(plant.state().eta(2) - 50.0) < 1.0);
  CHECK(plant.state().eta(1) > 0.8 * 0.5 * 1500.0);  // the surface current: 150 m at most
}

TEST(ShearCurrent, BodySinkingThroughTheShearFeelsItsAddedMass) {
  // A hull with only inertia and added mass, sinking at a constant w through a current
  // towards the north that grows with depth: (m + X_a) u_dot = X_a (dv_c/dz) w, so the
  // ground speed grows linearly and the water overtakes the body at m / (m + X_a) of the
  // shear rate. (Without the material derivative u would not change at all; a body of
  // added mass only, m = 0, would keep up with the water exactly.)
  PlantConfig config;
  config.vehicle = added_mass_only();
  Plant plant(config);
  const double shear = 0.01, w0 = 0.2, u0 = 0.3, z0 = 20.0, t = 30.0;
  PlantState s;
  s.eta(2) = z0;
  s.nu(0) = u0;
  s.nu(2) = w0;
  plant.reset(s);
  OceanCurrent current(sheared(0.3, 0.0, shear, 0.0));
  plant.advance(ActuatorCommand{}, current, static_cast<int>(t / config.step_s + 0.5));

  const double m_total = plant.mass_matrix()(0, 0);
  const double x_a = m_total - config.vehicle.mass_kg();
  const double u_expected = u0 + x_a / m_total * shear * w0 * t;
  DOUBLES_EQUAL(u_expected, plant.state().nu(0), 1e-12);
  DOUBLES_EQUAL(w0, plant.state().nu(2), 1e-12);
  DOUBLES_EQUAL(z0 + w0 * t, plant.state().eta(2), 1e-9);
  CHECK(plant.state().nu.tail<3>().norm() < 1e-12);  // no rotation
  CHECK(u_expected - u0 > 5e-3);

  const Vec6 nu_r = relative_velocity(plant.state(), current.velocity_ned_at(plant.state().eta(2)));
  const double u_r_expected =
      (u0 - 0.3 - shear * z0) - config.vehicle.mass_kg() / m_total * shear * w0 * t;
  DOUBLES_EQUAL(u_r_expected, nu_r(0), 1e-9);
}

TEST(ShearCurrent, RatesTakeTheGradientAtTheStatesDepth) {
  // rates() with a CurrentSample: with a zero gradient exactly the uniform-current rates;
  // with a gradient the difference is M^-1 M_A [R^T (dv_c/dz) z_dot; 0].
  const Plant plant(PlantConfig{});
  PlantState s;
  s.nu << 1.5, 0.1, 0.3, 0.02, -0.01, 0.04;
  s.eta << 0.0, 0.0, 25.0, 3.0 * kDeg, -10.0 * kDeg, 1.0;
  const Vec3 v(0.2, -0.1, 0.0);
  CurrentSample sample;
  sample.velocity_ned = v;
  const PlantRates uniform = plant.rates(s, ActuatorCommand{}, v);
  const PlantRates zero_gradient = plant.rates(s, ActuatorCommand{}, sample);
  CHECK(uniform.nu_dot == zero_gradient.nu_dot);
  sample.dvel_ddepth_ned = Vec3(0.004, 0.002, 0.0);
  const PlantRates with = plant.rates(s, ActuatorCommand{}, sample);
  const Mat3 r = rotation_body_to_ned(s.eta(3), s.eta(4), s.eta(5));
  const double z_dot = (r * s.nu.head<3>()).z();
  Mat6 m_a = plant.mass_matrix();
  m_a -= rigid_body_mass(plant.config().vehicle);
  Vec6 extra = Vec6::Zero();
  extra.head<3>() = r.transpose() * sample.dvel_ddepth_ned * z_dot;
  const Vec6 expected = plant.mass_matrix().inverse() * (m_a * extra);
  CHECK(((with.nu_dot - uniform.nu_dot) - expected).norm() < 1e-12 * (1.0 + expected.norm()));
  CHECK(expected.norm() > 1e-5);
}
