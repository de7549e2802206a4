// Inertia, Coriolis and restoring terms of the 6-DOF model (Fossen's handbook, ch. 3-4).
//
//   M = M_RB + M_A,   C_RB(nu) from M_RB by the skew-symmetric parametrisation,
//   g(eta): restoring forces of weight W at r_G and buoyancy B at r_B.
//
// Only C_RB enters the dynamics: Healey's velocity derivatives (Xwq, Xvr, Yr, Zq, Muq, Nr,
// ...) already contain the added-mass Coriolis and Munk terms, so adding C_A(nu_r) would
// count them twice (docs/vehicle-model.md).
#pragma once

#include "host_sim/plant/eigen_types.hpp"
#include "host_sim/plant/kinematics.hpp"
#include "host_sim/plant/vehicle_params.hpp"

namespace auv::sim {

Mat6 rigid_body_mass(const VehicleParams& p);
Mat6 added_mass(const VehicleParams& p);

/// C_RB(nu): skew-symmetric for every nu, so nu^T C_RB(nu) nu = 0.
Mat6 rigid_body_coriolis(const Mat6& m_rb, const Vec6& nu);

/// The rigid-body numbers that C_RB(nu) nu and g(eta) need, from VehicleParams once.
struct RigidBodyConstants {
  double mass_kg;
  Vec3 cg_m;                  ///< r_G
  Mat3 inertia_kgm2;          ///< about the origin, the tensor of rigid_body_mass()
  double net_weight_n;        ///< W - B
  Vec3 weight_moment_arm_nm;  ///< r_G W - r_B B
};

RigidBodyConstants rigid_body_constants(const VehicleParams& p);

/// C_RB(nu) nu without forming the matrix: with a = m (nu1 + nu2 x r_G) and
/// b = m r_G x nu1 + I nu2, C_RB nu = [nu2 x a; nu1 x a + nu2 x b].
[[gnu::always_inline]] inline Vec6 rigid_body_coriolis_force(const RigidBodyConstants& k,
                                                             const Vec6& nu) {
  // Written out: Eigen's cross() on unaligned 3-vectors costs twice the arithmetic here.
  const double u = nu(0), v = nu(1), w = nu(2), p = nu(3), q = nu(4), r = nu(5);
  const double m = k.mass_kg, xg = k.cg_m(0), yg = k.cg_m(1), zg = k.cg_m(2);
  const Mat3& i = k.inertia_kgm2;
  const double ax = m * (u + (q * zg - r * yg));
  const double ay = m * (v + (r * xg - p * zg));
  const double az = m * (w + (p * yg - q * xg));
  const double bx = m * (yg * w - zg * v) + (i(0, 0) * p + i(0, 1) * q + i(0, 2) * r);
  const double by = m * (zg * u - xg * w) + (i(1, 0) * p + i(1, 1) * q + i(1, 2) * r);
  const double bz = m * (xg * v - yg * u) + (i(2, 0) * p + i(2, 1) * q + i(2, 2) * r);
  Vec6 f;
  f << q * az - r * ay, r * ax - p * az, p * ay - q * ax, (v * az - w * ay) + (q * bz - r * by),
      (w * ax - u * az) + (r * bx - p * bz), (u * ay - v * ax) + (p * by - q * bx);
  return f;
}

/// g(eta), on the left-hand side of M nu_dot + C nu + D nu + g = tau.
[[gnu::always_inline]] inline Vec6 restoring_forces(const RigidBodyConstants& k,
                                                    const AttitudeTrig& a) {
  const double wb = k.net_weight_n;
  const double xw = k.weight_moment_arm_nm.x(), yw = k.weight_moment_arm_nm.y(),
               zw = k.weight_moment_arm_nm.z();
  const double cth_sphi = a.cth * a.sphi, cth_cphi = a.cth * a.cphi;
  Vec6 g;
  g << wb * a.sth, -wb * cth_sphi, -wb * cth_cphi, -yw * cth_cphi + zw * cth_sphi,
      zw * a.sth + xw * cth_cphi, -xw * cth_sphi - yw * a.sth;
  return g;
}

Vec6 restoring_forces(const VehicleParams& p, double phi_rad, double theta_rad);
Vec6 restoring_forces(const VehicleParams& p, const AttitudeTrig& a);

}  // namespace auv::sim
