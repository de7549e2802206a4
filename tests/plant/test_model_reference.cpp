// The plant's rates against the model written term by term as published (Healey's
// equations with 1/2 rho L^k at each term, the strip loop, C_RB as a matrix): the plant
// evaluates the same model from pre-scaled coefficients, regrouped for speed, so the two
// may differ by rounding only.
#include <cmath>
#include <numbers>
#include <random>

#include "host_sim/plant/plant.hpp"
#include "host_sim/plant/rigid_body.hpp"

// CppUTest last: its leak-detection macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace auv::sim;

namespace {

double rpm_to_radps(double rpm) {
  return rpm * 2.0 * std::numbers::pi / 60.0;
}

Vec6 reference_velocity_forces(const VehicleParams& p, const Vec6& nu_r) {
  const double half_rho = 0.5 * p.water_density_kgpm3, l = p.length_m;
  const double r2 = half_rho * std::pow(l, 2), r3 = half_rho * std::pow(l, 3),
               r4 = half_rho * std::pow(l, 4), r5 = half_rho * std::pow(l, 5);
  const HydroDerivatives& d = p.d;
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2), pr = nu_r(3), q = nu_r(4), r = nu_r(5);
  Vec6 f;
  f(0) = r2 * (d.Xvv * v * v + d.Xww * w * w) +
         r3 * (d.Xvr * v * r + d.Xwq * w * q + d.Xvp * v * pr) +
         r4 * (d.Xqq * q * q + d.Xrr * r * r + d.Xpr * pr * r + d.Xpp * pr * pr);
  f(1) = r2 * (d.Yv * u * v + d.Yvw * v * w) +
         r3 * (d.Yp * u * pr + d.Yr * u * r + d.Yvq * v * q + d.Ywp * w * pr + d.Ywr * w * r) +
         r4 * (d.Ypq * pr * q + d.Yqr * q * r);
  f(2) = r2 * (d.Zw * u * w + d.Zvv * v * v) +
         r3 * (d.Zq * u * q + d.Zvp * v * pr + d.Zvr * v * r) +
         r4 * (d.Zpp * pr * pr + d.Zpr * pr * r + d.Zrr * r * r);
  f(3) = r3 * (d.Kv * u * v + d.Kvw * v * w) +
         r4 * (d.Kp * u * pr + d.Kr * u * r + d.Kvq * v * q + d.Kwp * w * pr + d.Kwr * w * r) +
         r5 * (d.Kpq * pr * q + d.Kqr * q * r);
  f(4) = r3 * (d.Muw * u * w + d.Mvv * v * v) +
         r4 * (d.Muq * u * q + d.Mvp * v * pr + d.Mvr * v * r) +
         r5 * (d.Mpp * pr * pr + d.Mpr * pr * r + d.Mrr * r * r);
  f(5) = r3 * (d.Nv * u * v + d.Nvw * v * w) +
         r4 * (d.Np * u * pr + d.Nr * u * r + d.Nvq * v * q + d.Nwp * w * pr + d.Nwr * w * r) +
         r5 * (d.Npq * pr * q + d.Nqr * q * r);
  return f;
}

double reference_wash(const VehicleParams& p, double rpm, double u_r) {
  if (rpm <= 0.0 || u_r <= 0.0) {
    return -1.0;
  }
  const double u = std::max(u_r, 0.1);
  const double prop = p.prop_advance_m * rpm_to_radps(rpm) / u;
  const double ct = 0.008 * p.length_m * p.length_m * prop * prop / 2.0;
  const double ct1 = 0.008 * p.length_m * p.length_m / 2.0;
  return -1.0 + (std::sqrt(ct + 1.0) - 1.0) / (std::sqrt(ct1 + 1.0) - 1.0);
}

double reference_thrust(const VehicleParams& p, double rpm) {
  const double r2 = 0.5 * p.water_density_kgpm3 * p.length_m * p.length_m;
  const double advance = p.prop_advance_m * rpm_to_radps(rpm);
  return 0.5 * r2 * p.cd0 * advance * std::fabs(advance);
}

Vec6 reference_control_forces(const VehicleParams& p, const Vec6& nu_r, const ActuatorState& a) {
  const double half_rho = 0.5 * p.water_density_kgpm3, l = p.length_m;
  const double r2 = half_rho * std::pow(l, 2), r3 = half_rho * std::pow(l, 3),
               r4 = half_rho * std::pow(l, 4);
  const HydroDerivatives& d = p.d;
  const double u = nu_r(0), v = nu_r(1), w = nu_r(2), pr = nu_r(3), q = nu_r(4);
  const double r = nu_r(5), dr = a.rudder_rad, ds = a.stern_rad, uu = u * std::fabs(u);
  const double t_port = p.thrust_factor_port * reference_thrust(p, a.rpm_port);
  const double t_stbd = p.thrust_factor_stbd * reference_thrust(p, a.rpm_stbd);
  // The equivalent shaft gives the mean thrust of the two.
  const double mean = 0.5 * (p.thrust_factor_port * a.rpm_port * std::fabs(a.rpm_port) +
                             p.thrust_factor_stbd * a.rpm_stbd * std::fabs(a.rpm_stbd));
  const double eps = reference_wash(p, std::copysign(std::sqrt(std::fabs(mean)), mean), u);
  Vec6 f;
  f(0) = r3 * (d.Xrdr * u * r * dr + d.Xqds * u * q * ds) +
         r2 * (d.Xvdr * u * v * dr + d.Xwds * u * w * ds +
               (d.Xdsds * ds * ds + d.Xdrdr * dr * dr) * uu) +
         (r3 * d.Xqdsn * u * q * ds + r2 * (d.Xwdsn * u * w * ds + d.Xdsdsn * uu * ds * ds)) * eps +
         t_port + t_stbd - r2 * p.cd0 * uu;
  f(1) = r2 * d.Ydr * uu * dr;
  f(2) =
      r2 * d.Zds * uu * ds + (r3 * d.Zqn * u * q + r2 * (d.Zwn * u * w + d.Zdsn * uu * ds)) * eps;
  f(3) = r4 * d.Kpn * u * pr * eps;
  f(4) =
      r3 * d.Mds * uu * ds + (r4 * d.Mqn * u * q + r3 * (d.Mwn * u * w + d.Mdsn * uu * ds)) * eps;
  f(5) = r3 * d.Ndr * uu * dr + p.prop_lateral_offset_m * (t_port - t_stbd);
  return f;
}

Vec6 reference_cross_flow(const VehicleParams& p, const Vec6& nu_r) {
  const int n = p.cross_flow_strips;
  const double dx = p.length_m / n;
  Vec6 f = Vec6::Zero();
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * p.length_m + (i + 0.5) * dx;
    const double vl = nu_r(1) + x * nu_r(5), wl = nu_r(2) - x * nu_r(4);
    const double speed = std::hypot(vl, wl);
    const double dy = -0.5 * p.water_density_kgpm3 * p.cd_sway * p.strip_height_m * dx * speed * vl;
    const double dz =
        -0.5 * p.water_density_kgpm3 * p.cd_heave * p.strip_breadth_m * dx * speed * wl;
    f(1) += dy;
    f(2) += dz;
    f(4) -= x * dz;
    f(5) += x * dy;
  }
  return f;
}

// nu_dot and eta_dot of the published model, current constant in NED.
void reference_rates(const VehicleParams& p, const PlantState& s, const Vec3& current, Vec6& nu_dot,
                     Vec6& eta_dot) {
  const Mat6 m_rb = rigid_body_mass(p), m_a = added_mass(p);
  const Mat3 r = rotation_body_to_ned(s.eta(3), s.eta(4), s.eta(5));
  const Vec3 nu_c = r.transpose() * current;
  Vec6 nu_r = s.nu;
  nu_r.head<3>() -= nu_c;
  Vec6 nu_c_dot = Vec6::Zero();
  nu_c_dot.head<3>() = -s.nu.tail<3>().cross(nu_c);
  const Vec6 tau = reference_velocity_forces(p, nu_r) + reference_control_forces(p, nu_r, s.act) +
                   reference_cross_flow(p, nu_r) - rigid_body_coriolis(m_rb, s.nu) * s.nu -
                   restoring_forces(p, s.eta(3), s.eta(4)) + m_a * nu_c_dot;
  nu_dot = (m_rb + m_a).inverse() * tau;
  eta_dot = kinematics_jacobian(s.eta) * s.nu;
}

PlantState random_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  PlantState s;
  s.nu << 1.2 + 1.8 * unit(rng), 0.4 * unit(rng), 0.4 * unit(rng), 0.2 * unit(rng), 0.2 * unit(rng),
      0.3 * unit(rng);
  s.eta << 100.0 * unit(rng), 100.0 * unit(rng), 30.0 + 20.0 * unit(rng), 0.4 * unit(rng),
      0.5 * unit(rng), 3.1 * unit(rng);
  s.act = {0.35 * unit(rng), 0.35 * unit(rng), 2450.0 * unit(rng), 2450.0 * unit(rng)};
  return s;
}

}  // namespace

TEST_GROUP(ModelReference){};

TEST(ModelReference, RatesEqualTheTermByTermModelToRounding) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Plant plant(PlantConfig{});
  const VehicleParams& p = plant.config().vehicle;
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const PlantState s = random_state(rng);
    const Vec3 current(0.5 * unit(rng), 0.5 * unit(rng), 0.05 * unit(rng));
    Vec6 nu_dot, eta_dot;
    reference_rates(p, s, current, nu_dot, eta_dot);
    const PlantRates got = plant.rates(s, ActuatorCommand{}, current);
    // Rounding of terms up to ~1e4 N over ~6e3 kg: far below 1e-12 m/s^2.
    const double e_nu = (got.nu_dot - nu_dot).cwiseAbs().maxCoeff() / (1.0 + nu_dot.norm());
    const double e_eta = (got.eta_dot - eta_dot).cwiseAbs().maxCoeff() / (1.0 + eta_dot.norm());
    worst = std::max(worst, std::max(e_nu, e_eta));
  }
  CHECK(worst < 1e-13);
}

TEST(ModelReference, PerturbedVehicleRatesEqualTheTermByTermModel) {
  // A Monte Carlo draw: groups scaled, weak propellers, offsets moved.
  VehicleParams p = nps_auv2();
  p.d.Xudot *= 1.2, p.d.Yvdot *= 0.8, p.d.Mqdot *= 1.1, p.iy_kgm2 *= 1.05;
  p.d.Yv *= 0.9, p.d.Nr *= 1.15, p.d.Zds *= 0.85, p.d.Ndr *= 1.1, p.cd_sway *= 1.3;
  p.thrust_factor_port = 0.6, p.thrust_factor_stbd = 0.95;
  p.buoyancy_n += 150.0, p.cg_m[0] = 0.01, p.cb_m[2] = -0.005;
  PlantConfig config;
  config.vehicle = p;
  const Plant plant(config);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const PlantState s = random_state(rng);
    const Vec3 current(0.3 * unit(rng), 0.3 * unit(rng), 0.0);
    Vec6 nu_dot, eta_dot;
    reference_rates(p, s, current, nu_dot, eta_dot);
    const PlantRates got = plant.rates(s, ActuatorCommand{}, current);
    worst = std::max(worst, (got.nu_dot - nu_dot).cwiseAbs().maxCoeff() / (1.0 + nu_dot.norm()));
  }
  CHECK(worst < 1e-13);
}

TEST(ModelReference, FreeFunctionsEqualTheTermByTermForces) {
  std::mt19937_64 rng(7);
  const VehicleParams p = nps_auv2();
  for (int k = 0; k < 500; ++k) {
    const PlantState s = random_state(rng);
    const Vec6& nu_r = s.nu;
    const auto close = [](const Vec6& a, const Vec6& b) {
      return (a - b).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + b.cwiseAbs().maxCoeff());
    };
    CHECK(close(velocity_forces(p, nu_r), reference_velocity_forces(p, nu_r)));
    CHECK(close(control_forces(p, nu_r, s.act), reference_control_forces(p, nu_r, s.act)));
    CHECK(close(cross_flow_drag(p, nu_r), reference_cross_flow(p, nu_r)));
    DOUBLES_EQUAL(reference_thrust(p, s.act.rpm_port), propeller_thrust_n(p, s.act.rpm_port),
                  1e-12 * (1.0 + std::fabs(reference_thrust(p, s.act.rpm_port))));
    DOUBLES_EQUAL(reference_wash(p, s.act.rpm_port, nu_r(0)),
                  propeller_wash_factor(p, s.act.rpm_port, nu_r(0)), 1e-12);
  }
}

TEST(ModelReference, CoriolisForceEqualsTheMatrixTimesNu) {
  std::mt19937_64 rng(3);
  VehicleParams p = nps_auv2();
  p.cg_m[0] = 0.02;  // all three offsets, so that every term of C_RB is exercised
  p.cg_m[1] = -0.01;
  const Mat6 m_rb = rigid_body_mass(p);
  const RigidBodyConstants k = rigid_body_constants(p);
  for (int i = 0; i < 200; ++i) {
    const Vec6 nu = random_state(rng).nu;
    const Vec6 expected = rigid_body_coriolis(m_rb, nu) * nu;
    CHECK((rigid_body_coriolis_force(k, nu) - expected).norm() <= 1e-11 * (1.0 + expected.norm()));
  }
}
